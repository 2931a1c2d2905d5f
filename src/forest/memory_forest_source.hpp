// ForestSource over a forest held in memory (the CTM's result, or a test fixture). Band
// queries use an index sorted by y_max, with an active list for the usual top-to-bottom order.
#pragma once

#include "forest/forest_source.hpp"

namespace catoptric::forest {

class MemoryForestSource : public ForestSource {
 public:
  explicit MemoryForestSource(Forest forest);
  const Forest& header() const override { return forest_; }
  const Forest& forest() override { return forest_; }
  void subdivision_band(double y_lo, double y_hi, std::vector<Patch>& out) override;

 private:
  Forest forest_;
  std::vector<uint32_t> by_top_;  // subdivision indices by y_max, highest first
  size_t next_ = 0;               // first of by_top_ not yet active
  std::vector<uint32_t> active_;  // entered, not yet passed
  double last_hi_ = 0;
  bool started_ = false;
};

}  // namespace catoptric::forest
