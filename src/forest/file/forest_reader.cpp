// The .cpf reader's first pass: the header, the section table and the small sections (HEAD,
// NAME, NODE, CHNS, STAT), SUBP's block headers and the y-index. Patch records are decoded
// later, on demand (forest_patch_reader.cpp).
#include <cmath>
#include <cstring>

#include "core/error.hpp"
#include "forest/file/file_layout.hpp"
#include "forest/file/forest_codec.hpp"
#include "forest/file/forest_file.hpp"

namespace catoptric::forest {

using codec::crc_of;
using codec::In;
using namespace layout;

ForestFileReader::ForestFileReader(std::unique_ptr<ByteSource> bytes, std::string name)
    : bytes_(std::move(bytes)), name_(std::move(name)) {
  read_section_table();
  const HeadCounts counts = read_head();
  read_names(counts.spheres);
  read_nodes(counts.nodes, counts.spheres);
  read_chains();
  read_stats();
  read_shading();
  read_block_table();
  read_y_index();
}

// Magic, version, section count, the table and its CRC; every required tag present.
void ForestFileReader::read_section_table() {
  const uint64_t size = bytes_->size();
  auto fail = [&](uint64_t at, const std::string& why) {
    throw InputError(name_ + ": header at byte " + std::to_string(at) + ": " + why);
  };
  if (size < 16) fail(0, "file too short for a forest file (" + std::to_string(size) + " bytes)");
  std::string start(16, '\0');
  bytes_->read(0, 16, reinterpret_cast<uint8_t*>(start.data()));
  if (std::memcmp(start.data(), kMagic, 8) != 0) fail(0, "not a forest file (bad magic)");
  In h(start, 0, name_ + ": header");
  h.bytes(8);
  version_ = h.u32();
  if (version_ < kOldestForestFileVersion || version_ > kForestFileVersion)
    fail(8, "unsupported version " + std::to_string(version_) + " (this reader knows versions " +
                std::to_string(kOldestForestFileVersion) + " to " +
                std::to_string(kForestFileVersion) +
                "; rebuild the forest with `catoptric build`)");
  const uint32_t n = h.u32();
  if (n == 0 || n > kMaxSections) fail(12, "section count " + std::to_string(n) + " outside 1..16");
  const uint64_t table_end = 16 + 24ull * n + 4;
  if (size < table_end) fail(16, "truncated section table");
  std::string table(table_end, '\0');
  bytes_->read(0, table_end, reinterpret_cast<uint8_t*>(table.data()));
  In t(table, 0, name_ + ": section table");
  t.bytes(16);
  for (uint32_t k = 0; k < n; ++k) {
    SectionInfo s;
    const std::string tag = t.bytes(4);
    std::memcpy(s.tag, tag.data(), 4);
    s.crc = t.u32(), s.offset = t.u64(), s.length = t.u64();
    if (s.offset < table_end || s.offset > size || s.length > size - s.offset)
      fail(16 + 24 * k, "section " + tag + " (offset " + std::to_string(s.offset) + ", length " +
                            std::to_string(s.length) + ") lies outside the file of " +
                            std::to_string(size) + " bytes");
    for (const SectionInfo& o : sections_)
      if (std::memcmp(o.tag, s.tag, 4) == 0) fail(16 + 24 * k, "duplicate section " + tag);
    sections_.push_back(s);
  }
  const uint32_t crc = t.u32();
  if (crc != crc_of(table.data(), table_end - 4)) fail(table_end - 4, "section table CRC mismatch");
  for (const char* tag : kRequired) (void)section(tag);
}

// HEAD: camera, image size, tolerances, background, the counts, the grid.
ForestFileReader::HeadCounts ForestFileReader::read_head() {
  const SectionInfo& sh = section("HEAD");
  const std::string head_bytes = section_bytes(sh);
  In in(head_bytes, sh.offset, name_ + ": section HEAD");
  if (sh.length != kHeadBytes)
    in.fail("length " + std::to_string(sh.length) + ", expected " + std::to_string(kHeadBytes));
  CameraFrame& c = header_.camera;
  const uint8_t proj = in.u8();
  if (proj > 1) in.fail("unknown projection " + std::to_string(proj));
  c.projection = Projection(proj);
  in.bytes(3);
  for (double* v : {c.eye, c.forward, c.right, c.up})
    for (int k = 0; k < 3; ++k) v[k] = in.f64();
  c.half_width = in.f64(), c.half_height = in.f64();
  if (!(c.half_width > 0) || !(c.half_height > 0) || c.half_width > 1e300 || c.half_height > 1e300)
    in.fail("image plane half-size must be positive and finite");
  header_.image_width = in.u32(), header_.image_height = in.u32();
  if (header_.image_width < 1 || header_.image_height < 1 || header_.image_width > (1u << 20) ||
      header_.image_height > (1u << 20))
    in.fail("image size outside 1..1048576");
  header_.tolerance = in.f64(), header_.colour_tolerance = in.f64();
  if (header_.tolerance < 0 || header_.colour_tolerance < 0) in.fail("negative tolerance");
  header_.max_depth = in.u32();
  header_.background = in.colour64();
  HeadCounts counts;
  counts.spheres = in.u32(), counts.nodes = in.u32();
  additive_count_ = in.u32(), subdivision_count_ = in.u32();
  const uint32_t bits = in.u32();
  if (bits < 8 || bits > 48) in.fail("grid bits " + std::to_string(bits) + " outside 8..48");
  if (in.u32() != 0) in.fail("reserved field is not zero");
  quantum_ = 2 * c.half_height / std::ldexp(1.0, int(bits));
  // Every grid coordinate (|g| <= 2^50) must stay a finite, normal double, with room for the
  // arithmetic on it: a tiny half height made q zero, a huge one made coordinates infinite.
  if (!(quantum_ >= kMinGridStep) || quantum_ * double(codec::kMaxGridCoordinate) > kMaxCoordinate) {
    char q[32];
    std::snprintf(q, sizeof q, "%g", quantum_);
    in.fail(std::string("grid step 2h / 2^k = ") + q + " outside 1e-150..1e150 / 2^50 (h: half height, k: grid bits)");
  }
  in.end();
  return counts;
}

void ForestFileReader::read_names(uint32_t spheres) {
  const SectionInfo& s = section("NAME");
  const std::string data = inflated_section("NAME");
  In nm(data, s.offset, name_ + ": section NAME (inflated)");
  if (spheres > data.size() / 2)
    nm.fail("sphere count " + std::to_string(spheres) + " exceeds the section");
  for (uint32_t k = 0; k < spheres; ++k) {
    const uint64_t len = nm.var();
    if (len == 0 || len > kMaxNameBytes)
      nm.fail("sphere name length " + std::to_string(len) + " outside 1..255");
    std::string nmv = nm.bytes(size_t(len));
    if (nmv.find('\0') != std::string::npos) nm.fail("NUL in a sphere name");
    header_.sphere_names.push_back(std::move(nmv));
  }
  nm.end();
}

void ForestFileReader::read_nodes(uint32_t nodes, uint32_t spheres) {
  const SectionInfo& s = section("NODE");
  const std::string data = inflated_section("NODE");
  In nd(data, s.offset, name_ + ": section NODE (inflated)");
  if (nodes > data.size() / 14)
    nd.fail("node count " + std::to_string(nodes) + " exceeds the section");
  header_.nodes.reserve(nodes);
  for (uint32_t k = 0; k < nodes; ++k) {
    Node node;
    const uint64_t p1 = nd.var();
    if (p1 > k)
      nd.fail("node " + std::to_string(k) + " has parent " + std::to_string(p1 - 1) +
              " (a parent must come before its child)");
    node.parent = int32_t(int64_t(p1) - 1);
    node.level = node.parent < 0 ? 0 : header_.nodes[node.parent].level + 1;
    if (node.level >= nd.left()) nd.fail("node string longer than the section");
    for (uint32_t j = 0; j <= node.level; ++j) {
      const uint64_t sp = nd.var();
      if (sp >= spheres)
        nd.fail("node " + std::to_string(k) + " names sphere " + std::to_string(sp));
      node.string.push_back(uint32_t(sp));
    }
    node.own = nd.colour32();
    header_.nodes.push_back(std::move(node));
  }
  nd.end();
}

void ForestFileReader::read_chains() {
  const SectionInfo& s = section("CHNS");
  const std::string data = inflated_section("CHNS");
  In ch(data, s.offset, name_ + ": section CHNS (inflated)");
  const uint64_t count = ch.count(3, "chains");
  chains_.reserve(count);
  int64_t px = 0, py = 0;
  for (uint64_t k = 0; k < count; ++k) {
    const uint64_t h = ch.var();
    const bool straight = (h & 2) != 0, continues = (h & 1) != 0;
    const uint64_t segs = h >> 2;
    if (segs == 0) ch.fail("empty chain");
    if (segs > ch.left() / (straight ? 2 : 6))
      ch.fail("count of chain segments exceeds the bytes left");
    if (continues && k == 0) ch.fail("the first chain cannot continue a chain before it");
    std::vector<Bezier> chain(segs);
    auto next = [&]() { return ch.delta_point(px, py, quantum_); };
    Point prev = continues ? chains_.back().back().p[3] : next();
    for (Bezier& b : chain) {
      if (straight) {
        b = straight_on_grid(prev, next(), quantum_);
      } else {
        b.p[0] = prev;
        b.p[1] = next(), b.p[2] = next(), b.p[3] = next();
      }
      prev = b.p[3];
    }
    chains_.push_back(std::move(chain));
  }
  ch.end();
  header_.chains = chains_;
}

void ForestFileReader::read_stats() {
  for (const SectionInfo& ss : sections_) {
    if (std::memcmp(ss.tag, "STAT", 4) != 0) continue;
    const std::string stat_bytes = section_bytes(ss);
    In st(stat_bytes, ss.offset, name_ + ": section STAT");
    const uint32_t levels = st.u32();
    if (levels > kMaxStatLevels || ss.length != 4 + kStatLevelBytes * levels)
      st.fail("level count " + std::to_string(levels) + " does not match the section's " +
              std::to_string(ss.length) + " bytes (at most 17 levels of 48 bytes)");
    for (uint32_t l = 0; l < levels; ++l) {
      BuildLevelStats b;
      b.possible = st.u64(), b.traced = st.u64(), b.built = st.u64(), b.empty = st.u64();
      b.pruned_area = st.u64(), b.pruned_contribution = st.u64();
      header_.build_stats.push_back(b);
    }
    st.end();
  }
}

// SHAD (version 4, phong forests): the shading model and every sphere's geometry and material.
void ForestFileReader::read_shading() {
  if (version_ < 4) return;
  for (const SectionInfo& ss : sections_) {
    if (std::memcmp(ss.tag, "SHAD", 4) != 0) continue;
    const std::string data = section_bytes(ss);
    In in(data, ss.offset, name_ + ": section SHAD");
    if (in.u32() != kShadingPhong) in.fail("unknown shading model");
    SceneShading sh;
    sh.ambient = in.f64();
    const uint32_t lights = in.u32();
    const uint64_t want = 16 + kShadingLightBytes * uint64_t(lights) +
                          kShadingSphereBytes * header_.sphere_names.size();
    if (lights > kMaxShadingLights || ss.length != want)
      in.fail("length " + std::to_string(ss.length) + " does not match " + std::to_string(lights) +
              " lights and " + std::to_string(header_.sphere_names.size()) + " spheres");
    for (uint32_t k = 0; k < lights; ++k) {
      ShadingLight l;
      for (double& v : l.direction) v = in.f64();
      l.colour = in.colour64();
      sh.lights.push_back(l);
    }
    for (size_t k = 0; k < header_.sphere_names.size(); ++k) {
      ShadingSphere s;
      for (double& v : s.centre) v = in.f64();
      s.radius = in.f64();
      if (!(s.radius > 0)) in.fail("sphere radius must be positive");
      s.colour = in.colour64();
      s.reflectance = in.f64(), s.diffuse = in.f64(), s.specular = in.f64(), s.shininess = in.f64();
      sh.spheres.push_back(s);
    }
    in.end();
    header_.shading = std::move(sh);
  }
}

// SUBP: walk the block headers (u32 length, u32 CRC); there must be exactly one block per
// kBlockPatches patches (the last one holding the rest).
void ForestFileReader::read_block_table() {
  const SectionInfo& ss = section("SUBP");
  const uint32_t sub = subdivision_count_;
  const uint64_t want = (uint64_t(sub) + kBlockPatches - 1) / kBlockPatches;
  const uint64_t end = ss.offset + ss.length;
  for (uint64_t at = ss.offset; at < end;) {
    auto fail_at = [&](const std::string& why) {
      throw InputError(name_ + ": section SUBP at byte " + std::to_string(at) + ": " + why);
    };
    if (blocks_.size() >= want)
      fail_at("more blocks than " + std::to_string(sub) + " patches need");
    if (end - at < 8) fail_at("truncated block");
    uint8_t head[4];
    bytes_->read(at, 4, head);
    const uint64_t len = uint64_t(head[0]) | uint64_t(head[1]) << 8 | uint64_t(head[2]) << 16 |
                         uint64_t(head[3]) << 24;
    if (len > end - at - 8) fail_at("block longer than the section");
    blocks_.push_back(at);
    at += 8 + len;
  }
  if (blocks_.size() != want)
    throw InputError(name_ + ": section SUBP at byte " + std::to_string(ss.offset) + ": " +
                     std::to_string(blocks_.size()) + " blocks for " + std::to_string(sub) +
                     " patches (" + std::to_string(want) + " expected)");
}

// YIDX: per subdivision patch in SUBP's order, its rows (y_max descending) and its number.
void ForestFileReader::read_y_index() {
  const SectionInfo& sy = section("YIDX");
  const std::string data = inflated_section("YIDX");
  In yi(data, sy.offset, name_ + ": section YIDX (inflated)");
  const uint64_t entries = yi.count(3, "index entries");
  if (entries != subdivision_count_)
    yi.fail("index has " + std::to_string(entries) + " entries for " +
            std::to_string(subdivision_count_) + " patches");
  std::vector<bool> seen(entries, false);
  int64_t y1 = 0, idx = -1;
  for (uint64_t k = 0; k < entries; ++k) {
    YIndexEntry e;
    const int64_t dy = yi.coordinate();
    if (k > 0 && dy > 0) yi.fail("index not sorted by y_max, highest first");
    y1 += dy;
    const uint64_t height = yi.var();
    idx += 1 + yi.coordinate();
    if (y1 < -codec::kMaxGridCoordinate || y1 > codec::kMaxGridCoordinate ||
        height > uint64_t(2 * codec::kMaxGridCoordinate))
      yi.fail("index entry out of the grid's range");
    const int64_t y0 = y1 - int64_t(height);
    if (y0 < -codec::kMaxGridCoordinate) yi.fail("index entry out of the grid's range");
    if (idx < 0 || uint64_t(idx) >= entries || seen[size_t(idx)])
      yi.fail("index entry with a bad or repeated patch number");
    seen[size_t(idx)] = true;
    e.y_min = double(y0) * quantum_, e.y_max = double(y1) * quantum_;
    e.offset = blocks_[k / kBlockPatches];
    e.slot = uint32_t(k % kBlockPatches);
    e.index = uint32_t(idx);
    y_index_.push_back(e);
  }
  yi.end();
}

const SectionInfo& ForestFileReader::section(const char* tag) const {
  for (const SectionInfo& s : sections_)
    if (std::memcmp(s.tag, tag, 4) == 0) return s;
  throw InputError(name_ + ": section " + tag + " at byte 16: missing from the section table");
}

std::string ForestFileReader::section_bytes(const SectionInfo& s) {
  std::string data(s.length, '\0');
  bytes_->read(s.offset, s.length, reinterpret_cast<uint8_t*>(data.data()));
  if (crc_of(data.data(), data.size()) != s.crc)
    throw InputError(name_ + ": section " + std::string(s.tag) + " at byte " +
                     std::to_string(s.offset) + ": CRC mismatch");
  return data;
}

std::string ForestFileReader::inflated_section(const char* tag) {
  const SectionInfo& s = section(tag);
  return codec::inflate_payload(section_bytes(s), s.offset, name_ + ": section " + tag);
}

}  // namespace catoptric::forest
