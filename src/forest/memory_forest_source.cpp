#include "forest/memory_forest_source.hpp"

#include <algorithm>

namespace catoptric::forest {

MemoryForestSource::MemoryForestSource(Forest forest) : forest_(std::move(forest)) {
  by_top_.resize(forest_.subdivision.size());
  for (uint32_t i = 0; i < by_top_.size(); ++i) by_top_[i] = i;
  std::stable_sort(by_top_.begin(), by_top_.end(), [&](uint32_t a, uint32_t b) {
    return forest_.subdivision[a].y_max > forest_.subdivision[b].y_max;
  });
}

void MemoryForestSource::subdivision_band(double y_lo, double y_hi,
                                          std::vector<Patch>& out) {
  if (!started_ || y_hi > last_hi_) {  // not moving down: start over
    next_ = 0;
    active_.clear();
    started_ = true;
  }
  last_hi_ = y_hi;
  while (next_ < by_top_.size() && forest_.subdivision[by_top_[next_]].y_max >= y_lo)
    active_.push_back(by_top_[next_++]);
  // Patches wholly above this band are never needed again by later (lower) bands.
  std::erase_if(active_, [&](uint32_t i) { return forest_.subdivision[i].y_min > y_hi; });
  std::vector<uint32_t> hits = active_;
  std::sort(hits.begin(), hits.end());  // file order, whatever the query order
  for (uint32_t i : hits)
    if (forest_.subdivision[i].y_max >= y_lo) out.push_back(forest_.subdivision[i]);
}

}  // namespace catoptric::forest
