// ForestSource over a .cpf file, read lazily: the header, names, nodes, chains and y-index at
// open; subdivision patches one band at a time through the y-index (each patch parsed once
// while it is active, dropped when the bands have passed below it), with each node's flat
// colour contribution scanned once from the additive records for derived cell colours; the
// whole forest only if asked.
#pragma once

#include <map>
#include <optional>

#include "driver.hpp"
#include "forest/forest_file.hpp"

namespace catoptric::drivers {

class FileForestSource : public ForestSource {
 public:
  explicit FileForestSource(const std::string& path);  // "-": not seekable, refused
  FileForestSource(std::unique_ptr<forest::ByteSource> bytes, const std::string& name);
  const forest::Forest& header() const override { return reader_.header(); }
  const forest::Forest& forest() override;
  void subdivision_band(double y_lo, double y_hi, std::vector<forest::Patch>& out) override;
  forest::ForestFileReader& reader() { return reader_; }
  // Patches parsed so far by band queries (tests: each patch read once in top-down order).
  size_t patches_parsed() const { return parsed_; }

 private:
  forest::ForestFileReader reader_;
  std::optional<forest::Forest> all_;
  size_t next_ = 0;
  std::map<uint32_t, forest::Patch> active_;  // by patch number: deterministic order
  double last_hi_ = 0;
  bool started_ = false;
  size_t parsed_ = 0;
};

}  // namespace catoptric::drivers
