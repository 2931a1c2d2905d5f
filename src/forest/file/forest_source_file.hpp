// ForestSource over a .cpf file, read lazily: the header, names, nodes, chains and y-index at
// open; subdivision patches one band at a time through the y-index (each patch parsed once
// while it is active, dropped when the bands have passed below it), with each node's flat
// colour contribution scanned once from the additive records for derived cell colours; the
// whole forest only if asked.
#pragma once

#include <map>
#include <optional>

#include "forest/forest_source.hpp"
#include "forest/file/forest_file.hpp"

namespace catoptric::forest {

class FileForestSource : public ForestSource {
 public:
  // `threads` decode the whole forest when forest() is asked for (0: all cores).
  explicit FileForestSource(const std::string& path, int threads = 0);  // "-": not seekable, refused
  FileForestSource(std::unique_ptr<ByteSource> bytes, const std::string& name, int threads = 0);
  const Forest& header() const override { return reader_.header(); }
  const Forest& forest() override;
  const Forest& forest_compact() override;
  void subdivision_band(double y_lo, double y_hi, std::vector<Patch>& out) override;
  ForestFileReader& reader() { return reader_; }
  // Patches parsed so far by band queries (tests: each patch read once in top-down order).
  size_t patches_parsed() const { return parsed_; }

 private:
  ForestFileReader reader_;
  int threads_ = 0;
  std::optional<Forest> all_;
  bool compact_ = false;  // all_ was read by forest_compact()
  size_t next_ = 0;
  std::map<uint32_t, Patch> active_;  // by patch number: deterministic order
  double last_hi_ = 0;
  bool started_ = false;
  size_t parsed_ = 0;
};

}  // namespace catoptric::forest
