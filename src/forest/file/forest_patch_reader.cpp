// The .cpf reader's patch records: ADDP's records, SUBP's compressed blocks, and the whole-file
// and one-patch reads built on them.
#include <algorithm>
#include <map>

#include "core/error.hpp"
#include "core/parallel_for.hpp"
#include "forest/file/file_layout.hpp"
#include "forest/file/forest_codec.hpp"
#include "forest/file/forest_file.hpp"
#include "forest/mesh_tree.hpp"
#include "forest/trapezoids.hpp"

namespace catoptric::forest {

using codec::crc_of;
using codec::In;
using namespace layout;

namespace {

// Splits `count` records (varint length, payload) held in memory.
std::vector<std::string> split_records(const std::string& data, uint64_t base,
                                       const std::string& where, uint64_t count) {
  In in(data, base, where);
  if (count > data.size()) in.fail("patch count " + std::to_string(count) + " exceeds the section");
  std::vector<std::string> out;
  out.reserve(count);
  for (uint64_t k = 0; k < count; ++k) {
    const uint64_t len = in.var();
    if (len > in.left()) in.fail("patch record " + std::to_string(k) + " longer than the section");
    out.push_back(in.bytes(size_t(len)));
  }
  in.end();
  return out;
}

}  // namespace

// The boundary loops (chain references, each loop closed) and the trapezoids derived from
// them; returns the segments assembled.
uint64_t ForestFileReader::decode_loops(In& in, Patch& p) {
  uint64_t segments = 0;
  int64_t expected = 0;  // references are steps from one past the previous one
  const uint64_t loops = in.count(2, "loops");
  for (uint64_t k = 0; k < loops; ++k) {
    Loop l;
    l.chains = get_refs(in, chains_.size(), expected);
    for (const ChainRef& r : l.chains) segments += chains_[r.chain].size();
    if (segments > kMaxSegmentsPerPatch || segments_built_ + segments > kMaxSegmentsTotal)
      in.fail("patch assembles more segments than a forest may hold");
    l.segments = assemble_loop(chains_, l.chains);
    for (size_t s = 0; s < l.segments.size(); ++s) {
      const Point& a = l.segments[s].p[3];
      const Point& b = l.segments[(s + 1) % l.segments.size()].p[0];
      if (a.x != b.x || a.y != b.y)
        in.fail("loop is not closed: its chains do not join end to start");
    }
    p.boundary.push_back(std::move(l));
  }
  p.trapezoids = decompose_trapezoids(chains_, p.boundary);
  return segments;
}

// The colour kind and what it stores: a constant, a derived flat colour, a mesh tree (expanded
// into Coons patches on the trapezoid columns) or explicit Coons patches.
void ForestFileReader::decode_colour(In& in, Patch& p, bool subdivision, uint64_t& segments) {
  const uint64_t kind = in.var();
  if (kind > kDerivedFlat) in.fail("unknown colour mesh kind " + std::to_string(kind));
  if (kind == kDerivedFlat) {
    if (!subdivision)
      in.fail("an additive patch with a derived colour (kind 3 is for the subdivision)");
    const std::optional<Colour> c =
        derived_cell_colour(header_.nodes, header_.background, contributions(), p.node);
    if (!c) in.fail("derived colour, but a node on the path has no flat additive patch");
    p.colour.constant = *c;
    return;
  }
  p.colour.constant = in.colour32();
  if (kind == kMeshTree) {
    p.colour.tree = get_tree_codes(in);
    p.colour.tree_colours = get_tree_colours(in);
    std::string error;
    const uint64_t budget =
        kMaxSegmentsPerPatch > segments ? (kMaxSegmentsPerPatch - segments) / 4 : 0;
    if (!expand_mesh_tree(mesh_columns(p.trapezoids), p.colour.tree, p.colour.tree_colours,
                          size_t(budget), p.colour.mesh, &error))
      in.fail(error);
    segments += 4 * p.colour.mesh.size();
  }
  if (kind != kExplicitMesh) return;
  const uint64_t mesh = in.count(11 * 2 + 12, "Coons patches");
  if (mesh == 0) in.fail("empty explicit mesh");
  int64_t px = 0, py = 0;
  auto point = [&]() { return in.delta_point(px, py, quantum_); };
  for (uint64_t k = 0; k < mesh; ++k) {
    CoonsPatch c;
    c.edges[0].p[0] = point();
    for (int e = 0; e < 4; ++e) {
      if (e > 0) c.edges[e].p[0] = c.edges[e - 1].p[3];
      for (int j = 1; j < (e == 3 ? 3 : 4); ++j) c.edges[e].p[j] = point();
    }
    c.edges[3].p[3] = c.edges[0].p[0];
    for (Colour& col : c.corners) col = in.colour32();
    p.colour.mesh.push_back(c);
  }
}

Patch ForestFileReader::decode_patch(const std::string& payload, uint64_t at,
                                     const std::string& where, bool subdivision, bool compact) {
  In in(payload, at, where);
  Patch p;
  const uint64_t node = in.var();
  if (node >= header_.nodes.size())
    in.fail("patch names node " + std::to_string(node) + " of " +
            std::to_string(header_.nodes.size()));
  p.node = uint32_t(node);
  uint64_t segments = decode_loops(in, p);
  decode_colour(in, p, subdivision, segments);
  in.end();
  segments_built_ += segments;
  fit_box_to_geometry(p);
  if (compact) make_compact(p.colour);
  return p;
}

const std::vector<std::optional<Colour>>& ForestFileReader::contributions() {
  if (contributions_) return *contributions_;
  // The first record of each node, read up to its colour: node, loops (reference lists), kind.
  const SectionInfo& a = section("ADDP");
  const std::string data = inflated_section("ADDP");
  In in(data, a.offset, name_ + ": section ADDP (inflated)");
  std::vector<std::optional<Colour>> out(header_.nodes.size());
  std::vector<bool> seen(header_.nodes.size(), false);
  if (additive_count_ > data.size()) in.fail("patch count exceeds the section");
  for (uint32_t k = 0; k < additive_count_; ++k) {
    const uint64_t len = in.var();
    if (len > in.left()) in.fail("patch record " + std::to_string(k) + " longer than the section");
    const std::string rec = in.bytes(size_t(len));
    In r(rec, a.offset, name_ + ": section ADDP patch " + std::to_string(k));
    const uint64_t node = r.var();
    if (node >= out.size())
      r.fail("patch names node " + std::to_string(node) + " of " + std::to_string(out.size()));
    const uint64_t loops = r.count(2, "loops");
    for (uint64_t l = 0; l < loops; ++l) {
      const uint64_t refs = r.count(1, "chain references");
      for (uint64_t j = 0; j < refs; ++j) (void)r.var();
    }
    const uint64_t kind = r.var();
    if (seen[node]) continue;
    seen[node] = true;
    if (kind == kFlat) out[node] = r.colour32();
  }
  in.end();
  contributions_ = std::move(out);
  return *contributions_;
}

bool ForestFileReader::matches_index(const Patch& p, const YIndexEntry& e) const {
  const Quantizer Q{quantum_};
  return Q.plane(Q.floor_grid(p.y_min)) == e.y_min && Q.plane(Q.ceil_grid(p.y_max)) == e.y_max;
}

const std::vector<std::string>& ForestFileReader::subdivision_block(uint64_t offset,
                                                                    uint64_t* next) {
  const SectionInfo& s = section("SUBP");
  const std::string where = name_ + ": section SUBP";
  const uint64_t end = s.offset + s.length;
  if (offset < s.offset || offset + 8 > end)
    throw InputError(where + " at byte " + std::to_string(offset) + ": truncated block");
  uint8_t head[8];
  bytes_->read(offset, 8, head);
  uint32_t len = 0, crc = 0;
  for (int k = 0; k < 4; ++k)
    len |= uint32_t(head[k]) << (8 * k), crc |= uint32_t(head[4 + k]) << (8 * k);
  if (len > end - offset - 8)
    throw InputError(where + " at byte " + std::to_string(offset) +
                     ": block longer than the section");
  if (next) *next = offset + 8 + len;
  if (block_offset_ == offset) return block_;
  std::string z(len, '\0');
  bytes_->read(offset + 8, len, reinterpret_cast<uint8_t*>(z.data()));
  if (crc_of(z.data(), len) != crc)
    throw InputError(where + " at byte " + std::to_string(offset) + ": block CRC mismatch");
  const std::string raw = codec::inflate_payload(z, offset + 8, where + " block");
  In in(raw, offset + 8, where + " block (inflated)");
  // Every block holds kBlockPatches records but the last, which holds the rest.
  const size_t block =
      size_t(std::lower_bound(blocks_.begin(), blocks_.end(), offset) - blocks_.begin());
  if (block >= blocks_.size() || blocks_[block] != offset)
    throw InputError(where + " at byte " + std::to_string(offset) + ": not the start of a block");
  const size_t want =
      block + 1 < blocks_.size() ? kBlockPatches : subdivision_count_ - block * kBlockPatches;
  std::vector<std::string> records;
  while (in.left() > 0) {
    if (records.size() == want)
      in.fail("block holds more than its " + std::to_string(want) + " patches");
    const uint64_t n = in.var();
    if (n > in.left()) in.fail("patch record longer than the block");
    records.push_back(in.bytes(size_t(n)));
  }
  if (records.size() != want)
    in.fail("block holds " + std::to_string(records.size()) + " patches, expected " +
            std::to_string(want));
  block_ = std::move(records);
  block_offset_ = offset;
  return block_;
}

Forest ForestFileReader::read_all(int threads, bool meshes) {
  Forest f = header_;
  read_patches(threads, &f, !meshes);
  return f;
}

void ForestFileReader::verify_all(int threads) { read_patches(threads, nullptr); }

void ForestFileReader::read_patches(int threads, Forest* keep, bool compact) {
  if (resolve_threads(threads) == 1) return read_patches_on(1, keep, compact);
  try {
    read_patches_on(threads, keep, compact);
  } catch (const InputError&) {
    // Which of several bad records a parallel read meets first depends on the threads; read
    // again in order, so that the message names the first.
    if (keep) *keep = header_;
    read_patches_on(1, keep, compact);
  }
}

// Decodes every record: on `threads` threads, each into its own slot, or in order on one.
// segments_built_ is one atomic total, so the limit on what a file may make holds across the
// threads (each record checks it before assembling; threads at once may pass it by at most one
// record each). With no forest to keep, the records are decoded and checked the same way in
// batches and dropped: what `catoptric info` verifies without holding a protein's forest
// (il2.pdb's took 771 MB of heap).
void ForestFileReader::read_patches_on(int threads, Forest* keep, bool compact) {
  segments_built_ = 0;
  // (parallel_for on one thread is the loop in index order, on the calling thread.)
  const SectionInfo& a = section("ADDP");
  const std::string add_where = name_ + ": section ADDP (inflated)";
  const std::vector<std::string> add_records =
      split_records(inflated_section("ADDP"), a.offset, add_where, additive_count_);
  if (keep) {
    keep->additive.resize(add_records.size());
    parallel_for(add_records.size(), threads, [&](size_t k) {
      keep->additive[k] = decode_patch(add_records[k], a.offset, add_where, false, compact);
    });
    // The patches just decoded give the contributions derived colours sum: no second scan.
    if (!contributions_) contributions_ = flat_contributions(keep->additive, header_.nodes.size());
  } else {
    FlatContributions flat(header_.nodes.size());
    std::vector<Patch> batch;
    for (size_t b0 = 0; b0 < add_records.size(); b0 += kVerifyBatch) {
      batch.assign(std::min(kVerifyBatch, add_records.size() - b0), Patch{});
      parallel_for(batch.size(), threads,
                   [&](size_t k) { batch[k] = decode_patch(add_records[b0 + k], a.offset, add_where, false); });
      for (const Patch& p : batch) flat.add(p);
    }
    if (!contributions_) contributions_ = std::move(flat.colours);
  }
  // SUBP: every block in turn (CRC, inflate, records); each record goes where its index entry
  // says.
  const SectionInfo& s = section("SUBP");
  std::map<std::pair<uint64_t, uint32_t>, const YIndexEntry*> where_is;
  for (const YIndexEntry& e : y_index_) where_is[{e.offset, e.slot}] = &e;
  struct Record {
    std::string bytes;
    uint64_t at;
    const YIndexEntry* entry;
  };
  std::vector<Record> records;
  for (uint64_t at = s.offset; at < s.offset + s.length;) {
    uint64_t next = 0;
    const std::vector<std::string>& block = subdivision_block(at, &next);
    for (uint32_t k = 0; k < block.size(); ++k) {
      auto it = where_is.find({at, k});
      if (it == where_is.end())
        throw InputError(name_ + ": section SUBP at byte " + std::to_string(at) + ": patch " +
                         std::to_string(k) + " of the block is not in the y-index");
      records.push_back({block[k], at, it->second});
    }
    at = next;
  }
  if (records.size() != subdivision_count_)
    throw InputError(name_ + ": section SUBP at byte " + std::to_string(s.offset) + ": holds " +
                     std::to_string(records.size()) + " patches, the index " +
                     std::to_string(subdivision_count_));
  if (keep) keep->subdivision.resize(subdivision_count_);
  parallel_for(records.size(), threads, [&](size_t k) {
    const Record& r = records[k];
    const YIndexEntry& e = *r.entry;
    Patch p = decode_patch(r.bytes, r.at, name_ + ": section SUBP patch " + std::to_string(e.index),
                           true, compact);
    if (!matches_index(p, e))
      throw InputError(name_ + ": section YIDX at byte " + std::to_string(section("YIDX").offset) +
                       ": entry for patch " + std::to_string(e.index) + " does not match the patch");
    if (keep) keep->subdivision[e.index] = std::move(p);
  });
}

Patch ForestFileReader::read_subdivision_patch(const YIndexEntry& e) {
  const std::vector<std::string>& records = subdivision_block(e.offset, nullptr);
  const std::string where = name_ + ": section SUBP";
  if (e.slot >= records.size())
    throw InputError(where + " at byte " + std::to_string(e.offset) + ": block has no patch " +
                     std::to_string(e.slot));
  // A lazy reader streams the page: its assembly budget is per patch, not cumulative.
  segments_built_ = 0;
  Patch p =
      decode_patch(records[e.slot], e.offset, where + " patch " + std::to_string(e.index), true);
  if (!matches_index(p, e))
    throw InputError(where + " at byte " + std::to_string(e.offset) +
                     ": patch box differs from its index entry");
  return p;
}

Forest read_forest_file(const std::string& path) {
  ForestFileReader r(file_bytes(path), path);
  return r.read_all();
}

Forest decode_forest(const std::string& data, const std::string& name) {
  ForestFileReader r(memory_bytes(data), name);
  return r.read_all();
}

}  // namespace catoptric::forest
