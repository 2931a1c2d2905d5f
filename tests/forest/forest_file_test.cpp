// The .cpf file: byte layout per docs/forest-format.md, round trips, and hostile input.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstring>
#include <random>

#include "fixtures/forest_fixtures.hpp"
#include "forest/forest_file.hpp"
#include "forest_source_file.hpp"
#include "util/error.hpp"

namespace catoptric::forest {
namespace {

uint32_t get_u32(const std::string& s, size_t at) {
  uint32_t v = 0;
  for (int k = 0; k < 4; ++k) v |= uint32_t(uint8_t(s[at + k])) << (8 * k);
  return v;
}
uint64_t get_u64(const std::string& s, size_t at) {
  return get_u32(s, at) | uint64_t(get_u32(s, at + 4)) << 32;
}
void put_u32(std::string& s, size_t at, uint32_t v) {
  for (int k = 0; k < 4; ++k) s[at + k] = char((v >> (8 * k)) & 255);
}
double get_f64(const std::string& s, size_t at) {
  const uint64_t u = get_u64(s, at);
  double d;
  std::memcpy(&d, &u, 8);
  return d;
}

// Section table entry k, read by hand from the spec's layout.
struct Entry {
  std::string tag;
  uint32_t crc;
  uint64_t offset, length;
};
Entry entry(const std::string& f, int k) {
  const size_t at = 16 + 24 * k;
  return {f.substr(at, 4), get_u32(f, at + 4), get_u64(f, at + 8), get_u64(f, at + 16)};
}
int find_section(const std::string& f, const std::string& tag) {
  for (uint32_t k = 0; k < get_u32(f, 12); ++k)
    if (entry(f, k).tag == tag) return int(k);
  return -1;
}
// Recomputes every CRC (section payloads, then the table) with zlib, as a hostile writer would.
void fix_crcs(std::string& f) {
  const uint32_t n = get_u32(f, 12);
  for (uint32_t k = 0; k < n; ++k) {
    const Entry e = entry(f, k);
    put_u32(
        f, 16 + 24 * k + 4,
        uint32_t(crc32(0, reinterpret_cast<const Bytef*>(f.data() + e.offset), uInt(e.length))));
  }
  put_u32(f, 16 + 24 * n,
          uint32_t(crc32(0, reinterpret_cast<const Bytef*>(f.data()), uInt(16 + 24 * n))));
}

void expect_same_bezier(const Bezier& a, const Bezier& b) {
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(a.p[k].x, b.p[k].x);
    EXPECT_EQ(a.p[k].y, b.p[k].y);
  }
}

void expect_same_patch(const Patch& a, const Patch& b) {
  EXPECT_EQ(a.node, b.node);
  ASSERT_EQ(a.boundary.size(), b.boundary.size());
  for (size_t i = 0; i < a.boundary.size(); ++i) {
    ASSERT_EQ(a.boundary[i].segments.size(), b.boundary[i].segments.size());
    for (size_t k = 0; k < a.boundary[i].segments.size(); ++k)
      expect_same_bezier(a.boundary[i].segments[k], b.boundary[i].segments[k]);
  }
  ASSERT_EQ(a.trapezoids.size(), b.trapezoids.size());
  for (size_t i = 0; i < a.trapezoids.size(); ++i) {
    EXPECT_EQ(a.trapezoids[i].x0, b.trapezoids[i].x0);
    EXPECT_EQ(a.trapezoids[i].x1, b.trapezoids[i].x1);
    ASSERT_EQ(a.trapezoids[i].top.size(), b.trapezoids[i].top.size());
    ASSERT_EQ(a.trapezoids[i].bottom.size(), b.trapezoids[i].bottom.size());
    for (size_t k = 0; k < a.trapezoids[i].top.size(); ++k)
      expect_same_bezier(a.trapezoids[i].top[k], b.trapezoids[i].top[k]);
    for (size_t k = 0; k < a.trapezoids[i].bottom.size(); ++k)
      expect_same_bezier(a.trapezoids[i].bottom[k], b.trapezoids[i].bottom[k]);
  }
  EXPECT_EQ(a.colour.constant.r, b.colour.constant.r);
  EXPECT_EQ(a.colour.constant.b, b.colour.constant.b);
  ASSERT_EQ(a.colour.mesh.size(), b.colour.mesh.size());
  for (size_t i = 0; i < a.colour.mesh.size(); ++i)
    for (int e = 0; e < 4; ++e) {
      expect_same_bezier(a.colour.mesh[i].edges[e], b.colour.mesh[i].edges[e]);
      EXPECT_EQ(a.colour.mesh[i].corners[e].g, b.colour.mesh[i].corners[e].g);
    }
  EXPECT_LE(b.y_min, a.y_min);  // the stored box may only grow (to hold the control points)
  EXPECT_GE(b.y_max, a.y_max);
}

void expect_same_forest(const Forest& a, const Forest& b) {
  EXPECT_EQ(a.image_width, b.image_width);
  EXPECT_EQ(a.image_height, b.image_height);
  EXPECT_EQ(a.camera.half_width, b.camera.half_width);
  EXPECT_EQ(a.camera.projection, b.camera.projection);
  EXPECT_EQ(a.tolerance, b.tolerance);
  EXPECT_EQ(a.background.b, b.background.b);
  EXPECT_EQ(a.sphere_names, b.sphere_names);
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (size_t i = 0; i < a.nodes.size(); ++i) {
    EXPECT_EQ(a.nodes[i].parent, b.nodes[i].parent);
    EXPECT_EQ(a.nodes[i].string, b.nodes[i].string);
    EXPECT_EQ(a.nodes[i].own.g, b.nodes[i].own.g);
  }
  ASSERT_EQ(a.additive.size(), b.additive.size());
  for (size_t i = 0; i < a.additive.size(); ++i) expect_same_patch(a.additive[i], b.additive[i]);
  ASSERT_EQ(a.subdivision.size(), b.subdivision.size());
  for (size_t i = 0; i < a.subdivision.size(); ++i)
    expect_same_patch(a.subdivision[i], b.subdivision[i]);
}

TEST(ForestFile, LayoutFollowsTheSpec) {
  const Forest f = fixtures::fixture_discs();
  const std::string file = encode_forest(f);
  EXPECT_EQ(file.substr(0, 8), std::string("\x89"
                                           "CPF\r\n\x1a\n",
                                           8));
  EXPECT_EQ(get_u32(file, 8), 1u);
  const uint32_t n = get_u32(file, 12);
  EXPECT_EQ(n, 6u);
  EXPECT_EQ(get_u32(file, 16 + 24 * n),
            uint32_t(crc32(0, reinterpret_cast<const Bytef*>(file.data()), 16 + 24 * n)));
  uint64_t end = 16 + 24 * n + 4;
  for (uint32_t k = 0; k < n; ++k) {
    const Entry e = entry(file, k);
    EXPECT_EQ(e.offset, end) << e.tag;  // sections back to back
    end += e.length;
    EXPECT_EQ(e.crc, uint32_t(crc32(0, reinterpret_cast<const Bytef*>(file.data() + e.offset),
                                    uInt(e.length))));
  }
  EXPECT_EQ(end, file.size());
  const Entry head = entry(file, find_section(file, "HEAD"));
  ASSERT_EQ(head.length, 184u);
  EXPECT_EQ(uint8_t(file[head.offset]), 1);               // orthographic
  EXPECT_EQ(get_f64(file, head.offset + 4 + 96), 1.0);    // half_width
  EXPECT_EQ(get_f64(file, head.offset + 4 + 104), 0.75);  // half_height
  EXPECT_EQ(get_u32(file, head.offset + 116), 640u);
  EXPECT_EQ(get_u32(file, head.offset + 120), 480u);
  EXPECT_EQ(get_u32(file, head.offset + 168), 3u);  // spheres
  EXPECT_EQ(get_u32(file, head.offset + 172), 4u);  // nodes
  EXPECT_EQ(get_u32(file, head.offset + 176), 4u);  // additive patches
  EXPECT_EQ(get_u32(file, head.offset + 180), 5u);  // subdivision patches
  // The y-index: sorted by y_max, highest first, pointing at records inside SUBP.
  const Entry y = entry(file, find_section(file, "YIDX")),
              sub = entry(file, find_section(file, "SUBP"));
  ASSERT_EQ(get_u32(file, y.offset), 5u);
  for (int k = 0; k < 5; ++k) {
    const size_t at = y.offset + 4 + 32 * k;
    const uint64_t off = get_u64(file, at + 16);
    EXPECT_GE(off, sub.offset);
    EXPECT_LT(off, sub.offset + sub.length);
    if (k > 0) {
      EXPECT_LE(get_f64(file, at + 8), get_f64(file, at - 32 + 8));
    }
    const uint32_t idx = get_u32(file, at + 24);
    EXPECT_GE(get_f64(file, at + 8), f.subdivision[idx].y_max);  // grown to the control points
  }
}

TEST(ForestFile, RoundTripsEveryFixture) {
  for (const Forest& f :
       {fixtures::fixture_discs(), fixtures::fixture_phong(), fixtures::fixture_many(50)}) {
    const std::string bytes = encode_forest(f);
    const Forest back = decode_forest(bytes, "mem.cpf");
    expect_same_forest(f, back);
    EXPECT_EQ(encode_forest(back), bytes);
  }
}

TEST(ForestFile, LazyBandsReadEachPatchOnceAndMatchAFullScan) {
  const std::string bytes = encode_forest(fixtures::fixture_many(120));
  const Forest f = decode_forest(bytes, "mem.cpf");  // the stored boxes, as the index has them
  drivers::FileForestSource src(memory_bytes(bytes), "mem.cpf");
  EXPECT_EQ(src.header().nodes.size(), 120u);
  const double h = 0.75, step = 0.01;
  for (double y_hi = h; y_hi > -h; y_hi -= step) {
    std::vector<Patch> got;
    src.subdivision_band(y_hi - step, y_hi, got);
    std::vector<uint32_t> want, have;
    for (uint32_t i = 0; i < f.subdivision.size(); ++i)
      if (f.subdivision[i].y_max >= y_hi - step && f.subdivision[i].y_min <= y_hi)
        want.push_back(f.subdivision[i].node);
    for (const Patch& p : got) have.push_back(p.node);
    ASSERT_EQ(have, want) << "band at " << y_hi;
  }
  EXPECT_EQ(src.patches_parsed(), 120u);
}

void expect_input_error(const std::string& bytes, const std::string& must_contain = "") {
  try {
    drivers::FileForestSource src(memory_bytes(bytes), "bad.cpf");
    (void)src.forest();
    for (const YIndexEntry& e : src.reader().y_index())
      (void)src.reader().read_subdivision_patch(e);
    ADD_FAILURE() << "accepted a bad file";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("bad.cpf: ", 0), 0u) << msg;
    if (!must_contain.empty()) {
      EXPECT_NE(msg.find(must_contain), std::string::npos) << msg;
    }
  }
}

TEST(ForestFile, EveryTruncationIsRefused) {
  Forest f = fixtures::fixture_many(2);
  f.subdivision[1].colour.mesh = fixtures::fixture_phong().subdivision[0].colour.mesh;
  const std::string bytes = encode_forest(f);
  for (size_t len = 0; len < bytes.size(); ++len) expect_input_error(bytes.substr(0, len));
}

TEST(ForestFile, RandomBitFlipsAreRefused) {
  const std::string bytes = encode_forest(fixtures::fixture_discs());
  std::mt19937_64 rng(12345);
  for (int trial = 0; trial < 400; ++trial) {
    std::string bad = bytes;
    const size_t at = rng() % bad.size();
    bad[at] = char(bad[at] ^ (1 << (rng() % 8)));
    expect_input_error(bad);  // CRC32 detects every single-bit error
  }
}

TEST(ForestFile, HostileFilesWithValidCrcsAreRefused) {
  const std::string good = encode_forest(fixtures::fixture_discs());
  auto head_at = [&](const std::string& f) { return entry(f, find_section(f, "HEAD")).offset; };
  {  // absurd node count
    std::string f = good;
    put_u32(f, head_at(f) + 172, 0xFFFFFFF0u);
    fix_crcs(f);
    expect_input_error(f, "node count");
  }
  {  // absurd patch count
    std::string f = good;
    put_u32(f, head_at(f) + 180, 1u << 30);
    fix_crcs(f);
    expect_input_error(f, "SUBP");
  }
  {  // a node whose parent is itself (a cycle)
    std::string f = good;
    const Entry nodes = entry(f, find_section(f, "NODE"));
    put_u32(f, nodes.offset, 0);  // node 0's parent := 0
    fix_crcs(f);
    expect_input_error(f, "parent");
  }
  {  // a section past the end of the file
    std::string f = good;
    const int k = find_section(f, "SUBP");
    put_u32(f, 16 + 24 * k + 8, uint32_t(f.size() + 100));
    fix_crcs(f);
    expect_input_error(f, "outside the file");
  }
  {  // NaN coordinate inside a patch record (record CRC fixed too)
    std::string f = good;
    const Entry sub = entry(f, find_section(f, "SUBP"));
    const size_t rec = sub.offset, payload = rec + 8;
    const uint64_t nan = 0x7FF8000000000000ull;
    for (int k = 0; k < 8; ++k)
      f[payload + 4 + 32 + 4 + 4 + k] = char((nan >> (8 * k)) & 255);  // first point x
    put_u32(
        f, rec + 4,
        uint32_t(crc32(0, reinterpret_cast<const Bytef*>(f.data() + payload), get_u32(f, rec))));
    fix_crcs(f);
    expect_input_error(f, "not finite");
  }
  {  // a y-index entry pointing outside SUBP
    std::string f = good;
    const Entry y = entry(f, find_section(f, "YIDX"));
    put_u32(f, y.offset + 4 + 16, 3);
    put_u32(f, y.offset + 4 + 20, 0);
    fix_crcs(f);
    expect_input_error(f, "outside section SUBP");
  }
  {  // wrong magic and version
    std::string f = good;
    f[1] = 'X';
    expect_input_error(f, "magic");
    f = good;
    put_u32(f, 8, 2);
    expect_input_error(f, "version");
  }
}

}  // namespace
}  // namespace catoptric::forest
