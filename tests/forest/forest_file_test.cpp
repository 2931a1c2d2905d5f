// The .cpf file: byte layout per docs/forest-format.md, round trips, and hostile input.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstring>
#include <random>

#include "core/error.hpp"
#include "fixtures/forest_fixtures.hpp"
#include "forest/file/forest_file.hpp"
#include "forest/file/forest_source_file.hpp"
#include "forest/forest_equality.hpp"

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

// ---- reading the v3 layout by hand (docs/forest-format.md), independent of the reader ----

uint64_t get_var(const std::string& s, size_t& at) {
  uint64_t v = 0;
  for (int shift = 0;; shift += 7) {
    const uint8_t b = uint8_t(s.at(at++));
    v |= uint64_t(b & 0x7f) << shift;
    if (!(b & 0x80)) return v;
  }
}
int64_t get_zig(const std::string& s, size_t& at) {
  const uint64_t u = get_var(s, at);
  return int64_t(u >> 1) ^ -int64_t(u & 1);
}
void put_var(std::string& s, uint64_t v) {
  while (v >= 0x80) s.push_back(char((v & 0x7f) | 0x80)), v >>= 7;
  s.push_back(char(v));
}
std::string inflate(const std::string& wrapped) {
  const uint32_t raw = get_u32(wrapped, 0);
  std::string out(raw, '\0');
  uLongf n = raw;
  EXPECT_EQ(uncompress(reinterpret_cast<Bytef*>(out.data()), &n,
                       reinterpret_cast<const Bytef*>(wrapped.data() + 4), uLong(wrapped.size() - 4)),
            Z_OK);
  EXPECT_EQ(n, raw);
  return out;
}
std::string deflate(const std::string& raw) {
  uLongf n = compressBound(uLong(raw.size()));
  std::string z(n, '\0');
  compress2(reinterpret_cast<Bytef*>(z.data()), &n, reinterpret_cast<const Bytef*>(raw.data()), uLong(raw.size()), 9);
  z.resize(n);
  std::string out(4, '\0');
  put_u32(out, 0, uint32_t(raw.size()));
  return out + z;
}
std::string payload(const std::string& f, const std::string& tag) {
  const Entry e = entry(f, find_section(f, tag));
  return f.substr(e.offset, e.length);
}
// Rebuilds a file with one section's payload replaced: offsets and every CRC recomputed, as a
// hostile writer following the spec would.
std::string with_section(const std::string& f, const std::string& tag, const std::string& data) {
  const uint32_t n = get_u32(f, 12);
  std::vector<std::pair<std::string, std::string>> secs;
  for (uint32_t k = 0; k < n; ++k) {
    const Entry e = entry(f, int(k));
    secs.push_back({e.tag, e.tag == tag ? data : f.substr(e.offset, e.length)});
  }
  std::string out = f.substr(0, 16);
  uint64_t at = 16 + 24 * n + 4;
  for (auto& [t, d] : secs) {
    out += t;
    std::string w(20, '\0');
    put_u32(w, 0, uint32_t(crc32(0, reinterpret_cast<const Bytef*>(d.data()), uInt(d.size()))));
    for (int k = 0; k < 8; ++k) w[4 + k] = char((at >> (8 * k)) & 255), w[12 + k] = char((uint64_t(d.size()) >> (8 * k)) & 255);
    out += w;
    at += d.size();
  }
  std::string crc(4, '\0');
  put_u32(crc, 0, uint32_t(crc32(0, reinterpret_cast<const Bytef*>(out.data()), uInt(out.size()))));
  out += crc;
  for (auto& sd : secs) out += sd.second;
  return out;
}

// ---- comparing a forest with what a file gives back ----------------------------------------

Point eval(const Bezier& b, double t) {
  const double s = 1 - t;
  const double a = s * s * s, c = 3 * s * s * t, d = 3 * s * t * t, e = t * t * t;
  return {a * b.p[0].x + c * b.p[1].x + d * b.p[2].x + e * b.p[3].x,
          a * b.p[0].y + c * b.p[1].y + d * b.p[2].y + e * b.p[3].y};
}
// Signed area inside closed cubic segments (Gauss-Legendre, exact for the degree-5 integrand).
double area(const std::vector<Bezier>& segs) {
  static const double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
  static const double w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  double a = 0;
  for (const Bezier& b : segs)
    for (int k = 0; k < 8; ++k) {
      const double t = 0.5 + 0.5 * (k < 4 ? -x[k] : x[k - 4]), wk = 0.5 * w[k % 4];
      const Point p = eval(b, t), q = eval(b, std::min(1.0, t + 1e-7)), r = eval(b, std::max(0.0, t - 1e-7));
      const double dx = (q.x - r.x) / (std::min(1.0, t + 1e-7) - std::max(0.0, t - 1e-7));
      const double dy = (q.y - r.y) / (std::min(1.0, t + 1e-7) - std::max(0.0, t - 1e-7));
      a += wk * 0.5 * (p.x * dy - p.y * dx);
    }
  return a;
}
double trapezoid_area(const Trapezoid& t) {
  std::vector<Bezier> loop = t.bottom;
  auto line = [](Point a, Point b) {
    return Bezier{{a, {a.x + (b.x - a.x) / 3, a.y + (b.y - a.y) / 3}, {a.x + 2 * (b.x - a.x) / 3, a.y + 2 * (b.y - a.y) / 3}, b}};
  };
  loop.push_back(line(t.bottom.back().p[3], t.top.back().p[3]));
  for (auto it = t.top.rbegin(); it != t.top.rend(); ++it) loop.push_back({{it->p[3], it->p[2], it->p[1], it->p[0]}});
  loop.push_back(line(t.top.front().p[0], t.bottom.front().p[0]));
  return area(loop);
}
double distance_to(const std::vector<Bezier>& segs, Point p) {
  double best = 1e300;
  for (const Bezier& b : segs)
    for (int k = 0; k <= 512; ++k) {
      const Point q = eval(b, k / 512.0);
      best = std::min(best, std::hypot(q.x - p.x, q.y - p.y));
    }
  return best;
}

struct Box {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
};
Box control_box(const Patch& p) {
  Box b;
  auto take = [&](const Bezier& c) {
    for (const Point& q : c.p) b.x0 = std::min(b.x0, q.x), b.x1 = std::max(b.x1, q.x), b.y0 = std::min(b.y0, q.y), b.y1 = std::max(b.y1, q.y);
  };
  for (const Loop& l : p.boundary)
    for (const Bezier& c : l.segments) take(c);
  for (const CoonsPatch& c : p.colour.mesh)
    for (const Bezier& e : c.edges) take(e);
  return b;
}

// `b` is `a` written and read back: every boundary point within the grid's half step plus
// sampling slack, and trapezoids tiling the boundary. (A file re-cuts a hand-built patch's
// loops into x-monotone chains and derives its trapezoids, so geometry is compared by shape;
// every other field through expect_same_forest.)
void expect_close_patch(const Patch& a, const Patch& b, double q) {
  ASSERT_EQ(a.boundary.size(), b.boundary.size());
  double loops_area = 0, traps_area = 0;
  for (size_t i = 0; i < a.boundary.size(); ++i) {
    for (const Bezier& s : a.boundary[i].segments)
      for (double t : {0.0, 0.3, 0.7}) EXPECT_LE(distance_to(b.boundary[i].segments, eval(s, t)), q + 2e-3);
    loops_area += area(b.boundary[i].segments);
    EXPECT_NEAR(area(a.boundary[i].segments), area(b.boundary[i].segments), 1e-4);
  }
  for (const Trapezoid& t : b.trapezoids) {
    EXPECT_LE(t.x0, t.x1);
    traps_area += trapezoid_area(t);
  }
  EXPECT_NEAR(traps_area, std::abs(loops_area), 1e-9 + 1e-6 * std::abs(loops_area));
  // The box is not stored: it is the extremes of the control points read back, which lie
  // within q / 2 of those written.
  const Box cb = control_box(b), ca = control_box(a);
  EXPECT_EQ(b.x_min, cb.x0);
  EXPECT_EQ(b.x_max, cb.x1);
  EXPECT_EQ(b.y_min, cb.y0);
  EXPECT_EQ(b.y_max, cb.y1);
  EXPECT_NEAR(cb.y0, ca.y0, q);
  EXPECT_NEAR(cb.y1, ca.y1, q);
}

// The forest without the geometry a file re-cuts (chains, loops, trapezoids, boxes).
Forest without_recut_geometry(Forest f) {
  f.chains.clear();
  for (auto* view : {&f.additive, &f.subdivision})
    for (Patch& p : *view) {
      p.boundary.clear();
      p.trapezoids.clear();
      p.x_min = p.x_max = p.y_min = p.y_max = 0;
    }
  return f;
}

void expect_close_forest(const Forest& a, const Forest& b, double q) {
  // Every other field of every record: colours as float32, mesh corners on the grid.
  test::expect_same_forest(without_recut_geometry(a), without_recut_geometry(b),
                           {q / 2 * (1 + 1e-9), 1e-6, 1e-6});
  ASSERT_EQ(a.additive.size(), b.additive.size());
  for (size_t i = 0; i < a.additive.size(); ++i) expect_close_patch(a.additive[i], b.additive[i], q);
  ASSERT_EQ(a.subdivision.size(), b.subdivision.size());
  for (size_t i = 0; i < a.subdivision.size(); ++i) expect_close_patch(a.subdivision[i], b.subdivision[i], q);
}

TEST(ForestFile, LayoutFollowsTheSpec) {
  const Forest f = fixtures::fixture_discs();
  const std::string file = encode_forest(f);
  EXPECT_EQ(file.substr(0, 8), std::string("\x89" "CPF\r\n\x1a\n", 8));
  EXPECT_EQ(get_u32(file, 8), 4u);
  const uint32_t n = get_u32(file, 12);
  EXPECT_EQ(n, 7u);
  EXPECT_EQ(get_u32(file, 16 + 24 * n),
            uint32_t(crc32(0, reinterpret_cast<const Bytef*>(file.data()), 16 + 24 * n)));
  uint64_t end = 16 + 24 * n + 4;
  for (uint32_t k = 0; k < n; ++k) {
    const Entry e = entry(file, k);
    EXPECT_EQ(e.offset, end) << e.tag;  // sections back to back
    end += e.length;
    EXPECT_EQ(e.crc, uint32_t(crc32(0, reinterpret_cast<const Bytef*>(file.data() + e.offset), uInt(e.length))));
  }
  EXPECT_EQ(end, file.size());
  const Entry head = entry(file, find_section(file, "HEAD"));
  ASSERT_EQ(head.length, 192u);
  EXPECT_EQ(uint8_t(file[head.offset]), 1);               // orthographic
  EXPECT_EQ(get_f64(file, head.offset + 4 + 96), 1.0);    // half_width
  EXPECT_EQ(get_f64(file, head.offset + 4 + 104), 0.75);  // half_height
  EXPECT_EQ(get_u32(file, head.offset + 116), 640u);
  EXPECT_EQ(get_u32(file, head.offset + 120), 480u);
  EXPECT_EQ(get_u32(file, head.offset + 168), 3u);  // spheres
  EXPECT_EQ(get_u32(file, head.offset + 172), 4u);  // nodes
  EXPECT_EQ(get_u32(file, head.offset + 176), 4u);  // additive patches
  EXPECT_EQ(get_u32(file, head.offset + 180), 5u);  // subdivision patches
  const uint32_t bits = get_u32(file, head.offset + 184);
  // q = 2h / 2^bits is the largest such step within tolerance / 4 (tolerance 1e-7, h 0.75).
  const double q = 1.5 / std::ldexp(1.0, int(bits));
  EXPECT_LE(q, 1e-7 / 4);
  EXPECT_GT(2 * q, 1e-7 / 4);
  // NAME: zlib-wrapped varint-prefixed names.
  const std::string names = inflate(payload(file, "NAME"));
  size_t at = 0;
  for (const std::string& want : f.sphere_names) {
    const uint64_t len = get_var(names, at);
    EXPECT_EQ(names.substr(at, len), want);
    at += len;
  }
  EXPECT_EQ(at, names.size());
  // CHNS: every chain by hand: header 4 n + 2 straight + continues, then its points (a
  // straight chain only its segments' ends, a continuing one not its start); every point within
  // the image plane's box.
  const std::string chains = inflate(payload(file, "CHNS"));
  at = 0;
  const uint64_t nchains = get_var(chains, at);
  EXPECT_GT(nchains, 0u);
  int64_t gx = 0, gy = 0;
  for (uint64_t c = 0; c < nchains; ++c) {
    const uint64_t h = get_var(chains, at);
    const uint64_t segs = h >> 2;
    ASSERT_GT(segs, 0u);
    if (c == 0) {
      EXPECT_EQ(h & 1, 0u);  // nothing to continue from
    }
    const uint64_t points = ((h & 2) ? segs : 3 * segs) + ((h & 1) ? 0 : 1);
    for (uint64_t k = 0; k < points; ++k) {
      gx += get_zig(chains, at), gy += get_zig(chains, at);
      EXPECT_LE(std::abs(double(gx) * q), 1.0 + 1e-6);
      EXPECT_LE(std::abs(double(gy) * q), 0.75 + 1e-6);
    }
  }
  EXPECT_EQ(at, chains.size());
  // SUBP: blocks of (u32 length, u32 CRC, wrapped records), 64 records each but the last.
  const Entry sub = entry(file, find_section(file, "SUBP"));
  std::vector<std::vector<std::string>> blocks;
  for (uint64_t b = 0; b < sub.length;) {
    const uint32_t len = get_u32(file, sub.offset + b);
    const std::string z = file.substr(sub.offset + b + 8, len);
    EXPECT_EQ(get_u32(file, sub.offset + b + 4), uint32_t(crc32(0, reinterpret_cast<const Bytef*>(z.data()), uInt(len))));
    const std::string raw = inflate(z);
    blocks.emplace_back();
    for (size_t r = 0; r < raw.size();) {
      const uint64_t n = get_var(raw, r);
      blocks.back().push_back(raw.substr(r, n));
      r += n;
    }
    b += 8 + len;
  }
  ASSERT_EQ(blocks.size(), 1u);
  EXPECT_EQ(blocks[0].size(), 5u);
  // YIDX: y_max as steps (never up), the height, the patch number as a step from one past the
  // previous; entry j is record j of the block. Each record starts with its node.
  const std::string yidx = inflate(payload(file, "YIDX"));
  at = 0;
  ASSERT_EQ(get_var(yidx, at), 5u);
  int64_t y1 = 0, idx = -1;
  std::vector<int> seen(5, 0);
  for (int k = 0; k < 5; ++k) {
    const int64_t dy = get_zig(yidx, at);
    if (k > 0) {
      EXPECT_LE(dy, 0);
    }
    y1 += dy;
    const int64_t y0 = y1 - int64_t(get_var(yidx, at));
    idx += 1 + get_zig(yidx, at);
    ASSERT_GE(idx, 0);
    ASSERT_LT(idx, 5);
    ++seen[idx];
    const Patch& p = f.subdivision[size_t(idx)];
    EXPECT_NEAR(double(y1) * q, p.y_max, 2 * q);
    EXPECT_NEAR(double(y0) * q, p.y_min, 2 * q);
    size_t r = 0;
    EXPECT_EQ(get_var(blocks[0][size_t(k)], r), p.node);
  }
  EXPECT_EQ(at, yidx.size());
  for (int c : seen) EXPECT_EQ(c, 1);
}

TEST(ForestFile, RoundTripsEveryFixture) {
  for (const Forest& f : {fixtures::fixture_discs(), fixtures::fixture_phong(), fixtures::fixture_many(50)}) {
    const std::string bytes = encode_forest(f);
    const Forest back = decode_forest(bytes, "mem.cpf");
    const double q = 2 * f.camera.half_height / std::ldexp(1.0, int(get_u32(bytes, entry(bytes, find_section(bytes, "HEAD")).offset + 184)));
    expect_close_forest(f, back, q);
    EXPECT_EQ(encode_forest(back), bytes);  // a second trip changes nothing, bit for bit:
    test::expect_same_forest(back, decode_forest(encode_forest(back), "again.cpf"));  // every field
  }
}

TEST(ForestFile, LazyBandsReadEachPatchOnceAndMatchAFullScan) {
  const std::string bytes = encode_forest(fixtures::fixture_many(120));
  const Forest f = decode_forest(bytes, "mem.cpf");  // the stored boxes, as the index has them
  forest::FileForestSource src(memory_bytes(bytes), "mem.cpf");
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
    forest::FileForestSource src(memory_bytes(bytes), "bad.cpf");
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

// read_all decodes its records on several threads: the forest is the one read on one thread,
// field for field, and a bad file gets the same message either way (the first bad record's,
// as a read in order finds it), here for flips in many places of a file of several blocks.
TEST(ForestFile, ReadOnSeveralThreadsIsTheReadInOrder) {
  Forest many = fixtures::fixture_many(300);
  many.subdivision[7].colour.mesh = fixtures::fixture_phong().subdivision[0].colour.mesh;
  const std::string bytes = encode_forest(many);
  // The writer's bytes do not depend on its threads either.
  EXPECT_EQ(encode_forest(many, 1), bytes);
  EXPECT_EQ(encode_forest(many, 3), bytes);
  auto read = [&](const std::string& b, int threads) {
    forest::ForestFileReader r(memory_bytes(b), "bad.cpf");
    return r.read_all(threads);
  };
  test::expect_same_forest(read(bytes, 1), read(bytes, 3));
  std::mt19937_64 rng(7);
  int refused = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::string bad = bytes;
    // Two flips: a parallel read may meet either first.
    for (int k = 0; k < 2; ++k) {
      const size_t at = rng() % bad.size();
      bad[at] = char(bad[at] ^ (1 << (rng() % 8)));
    }
    std::string one, three;
    try {
      (void)read(bad, 1);
    } catch (const InputError& e) {
      one = e.what();
    }
    try {
      (void)read(bad, 3);
    } catch (const InputError& e) {
      three = e.what();
    }
    EXPECT_EQ(one, three) << trial;
    refused += !one.empty();
  }
  EXPECT_GT(refused, 30);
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
  auto head_with = [&](size_t field, uint32_t value) {
    std::string h = payload(good, "HEAD");
    put_u32(h, field, value);
    return with_section(good, "HEAD", h);
  };
  expect_input_error(head_with(172, 0xFFFFFFF0u), "node count");  // absurd node count
  expect_input_error(head_with(180, 1u << 30), "SUBP");           // absurd patch count
  expect_input_error(head_with(184, 60), "grid bits");
  {  // a node whose parent is itself (a cycle)
    std::string raw = inflate(payload(good, "NODE"));
    raw[0] = 1;  // node 0's parent + 1 := 1
    expect_input_error(with_section(good, "NODE", deflate(raw)), "parent");
  }
  {  // a stated inflated length beyond zlib's ratio
    std::string w = payload(good, "NODE");
    put_u32(w, 0, 0x7FFFFFF0u);
    expect_input_error(with_section(good, "NODE", w), "stated length");
  }
  {  // corrupt compressed data with a valid CRC
    std::string w = payload(good, "CHNS");
    w[w.size() / 2] = char(w[w.size() / 2] ^ 0x55);
    expect_input_error(with_section(good, "CHNS", w), "");
  }
  {  // a coordinate outside the grid's range
    std::string raw;
    put_var(raw, 1), put_var(raw, 4);  // one chain of one cubic
    put_var(raw, uint64_t(1) << 60);
    expect_input_error(with_section(good, "CHNS", deflate(raw)), "coordinate out of range");
  }
  {  // a loop referring to a chain that does not exist
    const std::string add = inflate(payload(good, "ADDP"));
    size_t at = 0;
    const uint64_t len = get_var(add, at);
    const size_t body = at;
    for (int k = 0; k < 3; ++k) get_var(add, at);  // node, loops, refs
    std::string rec = add.substr(body, at - body);
    put_var(rec, 1000000);  // the first reference
    size_t after = at;
    get_var(add, after);
    rec += add.substr(after, body + len - after);
    std::string raw;
    put_var(raw, rec.size());
    raw += rec + add.substr(body + len);
    expect_input_error(with_section(good, "ADDP", deflate(raw)), "reference to chain");
  }
  {  // a section past the end of the file
    std::string f = good;
    const int k = find_section(f, "SUBP");
    put_u32(f, 16 + 24 * k + 8, uint32_t(f.size() + 100));
    fix_crcs(f);
    expect_input_error(f, "outside the file");
  }
  {  // a y-index not sorted by y_max (the second entry steps up)
    const std::string y = inflate(payload(good, "YIDX"));
    size_t at = 0;
    get_var(y, at);
    get_zig(y, at), get_var(y, at), get_zig(y, at);
    std::string raw = y.substr(0, at);
    put_var(raw, 2);  // zig(+1)
    get_zig(y, at);
    raw += y.substr(at);
    expect_input_error(with_section(good, "YIDX", deflate(raw)), "not sorted");
  }
  {  // a SUBP with one block more than its patches need
    const std::string s = payload(good, "SUBP");
    expect_input_error(with_section(good, "SUBP", s + s), "blocks");
  }
  {  // a derived colour in an additive record (kind 3 is for the subdivision only)
    const std::string add = inflate(payload(good, "ADDP"));
    size_t at = 0;
    const uint64_t len = get_var(add, at);
    const size_t body = at;
    get_var(add, at);  // node
    const uint64_t loops = get_var(add, at);
    for (uint64_t l = 0; l < loops; ++l) {
      const uint64_t n = get_var(add, at);
      for (uint64_t k = 0; k < n; ++k) get_var(add, at);
    }
    std::string rec = add.substr(body, at - body);
    put_var(rec, 3);  // kind 3, and nothing after it
    std::string raw;
    put_var(raw, rec.size());
    raw += rec + add.substr(body + len);
    expect_input_error(with_section(good, "ADDP", deflate(raw)), "derived colour");
  }
  {  // wrong magic and version
    std::string f = good;
    f[1] = 'X';
    expect_input_error(f, "magic");
    f = good;
    put_u32(f, 8, 1);
    expect_input_error(f, "version");
  }
}

}  // namespace
}  // namespace catoptric::forest
