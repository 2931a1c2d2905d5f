#include "forest/file/forest_source_file.hpp"

#include "core/error.hpp"
#include "forest/mesh_tree.hpp"

namespace catoptric::forest {

namespace {
std::unique_ptr<ByteSource> open_bytes(const std::string& path) {
  if (path == "-") throw InputError("-: a forest file must be a seekable file, not stdin");
  return file_bytes(path);
}
}  // namespace

FileForestSource::FileForestSource(const std::string& path, int threads)
    : reader_(open_bytes(path), path), threads_(threads) {}

FileForestSource::FileForestSource(std::unique_ptr<ByteSource> bytes, const std::string& name,
                                   int threads)
    : reader_(std::move(bytes), name), threads_(threads) {}

const Forest& FileForestSource::forest() {
  if (!all_) all_ = reader_.read_all(threads_);
  if (compact_) {  // asked for compact first: expand now
    std::vector<CoonsPatch> mesh;
    for (std::vector<Patch>* view : {&all_->additive, &all_->subdivision})
      for (Patch& p : *view)
        if (p.colour.compact()) p.colour.mesh = patch_mesh(p, mesh);
    compact_ = false;
  }
  return *all_;
}

const Forest& FileForestSource::forest_compact() {
  if (!all_) all_ = reader_.read_all(threads_, false), compact_ = true;
  return *all_;
}

void FileForestSource::subdivision_band(double y_lo, double y_hi, std::vector<Patch>& out) {
  const auto& index = reader_.y_index();
  if (!started_ || y_hi > last_hi_) {  // not moving down the page: start over
    next_ = 0;
    active_.clear();
    started_ = true;
  }
  last_hi_ = y_hi;
  while (next_ < index.size() && index[next_].y_max >= y_lo) {
    const YIndexEntry& e = index[next_++];
    if (e.y_min > y_hi) continue;  // wholly above this band: later bands never need it
    active_.emplace(e.index, reader_.read_subdivision_patch(e));
    ++parsed_;
  }
  for (auto it = active_.begin(); it != active_.end();) {
    if (it->second.y_min > y_hi) {
      it = active_.erase(it);
      continue;
    }
    if (it->second.y_max >= y_lo) out.push_back(it->second);
    ++it;
  }
}

}  // namespace catoptric::forest
