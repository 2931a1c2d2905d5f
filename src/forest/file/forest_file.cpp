#include "forest/file/forest_file.hpp"

#include <sys/stat.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <map>

#include "io/output_file.hpp"
#include "forest/file/forest_codec.hpp"
#include "forest/mesh_tree.hpp"
#include "forest/trapezoids.hpp"
#include "core/error.hpp"

namespace catoptric::forest {

using codec::crc_of;
using codec::In;
using codec::Out;

namespace {

constexpr char kMagic[8] = {'\x89', 'C', 'P', 'F', '\r', '\n', '\x1a', '\n'};
constexpr uint32_t kMaxSections = 16;
constexpr size_t kHeadBytes = 192;
constexpr uint32_t kMaxNameBytes = 255;
const char* const kRequired[] = {"HEAD", "NAME", "NODE", "CHNS", "ADDP", "SUBP", "YIDX"};
// Bounds on assembled geometry: a small hostile file cannot make the reader build a huge one.
constexpr uint64_t kMaxSegmentsPerPatch = 1u << 22;
constexpr uint64_t kMaxSegmentsTotal = 1u << 26;
constexpr size_t kBlockPatches = 64;  // subdivision patches per compressed SUBP block
constexpr double kColourScale = 4096;  // fixed point of mesh-tree vertex colours (0.06/255)
constexpr double kMinGridStep = 1e-150, kMaxCoordinate = 1e150;  // bounds of q and of q * 2^50

uint32_t quant_bits_for(const Forest& f) { return file_grid_bits(f.camera.half_height, f.tolerance); }

struct Quantizer {
  double q;
  int64_t grid(double v) const { return int64_t(std::llround(v / q)); }
  double plane(int64_t g) const { return double(g) * q; }
  Point snap(const Point& p) const { return snap_to_grid(p, q); }
  // Grid bounds holding [lo, hi] (so that plane(lo_g) <= lo and plane(hi_g) >= hi exactly).
  int64_t floor_grid(double v) const {
    int64_t g = int64_t(std::floor(v / q));
    while (plane(g) > v) --g;
    return g;
  }
  int64_t ceil_grid(double v) const {
    int64_t g = int64_t(std::ceil(v / q));
    while (plane(g) < v) ++g;
    return g;
  }
};

// ---- geometry shared by writer and reader -----------------------------------------------

// The patch geometry rebuilt from chain references, exactly as a reader rebuilds it.
struct PatchRefs {
  std::vector<std::vector<ChainRef>> loops;
};

// A closed loop of arbitrary cubics as x-monotone chains (split at x-extrema, cut where the
// x direction turns), for patches that come without shared chains (hand-built forests).
std::vector<std::vector<Bezier>> monotone_chains(const std::vector<Bezier>& loop) {
  std::vector<Bezier> pieces;
  for (const Bezier& c : loop) {
    // dx/dt = A t^2 + B t + C
    const double a = c.p[1].x - c.p[0].x, b = c.p[2].x - c.p[1].x, d = c.p[3].x - c.p[2].x;
    const double A = 3 * (a - 2 * b + d), B = 6 * (b - a), C = 3 * a;
    std::vector<double> ts;
    if (std::abs(A) > 1e-300) {
      const double disc = B * B - 4 * A * C;
      if (disc >= 0) {
        const double r = std::sqrt(disc);
        ts = {(-B - r) / (2 * A), (-B + r) / (2 * A)};
      }
    } else if (std::abs(B) > 1e-300) {
      ts = {-C / B};
    }
    std::sort(ts.begin(), ts.end());
    Bezier rest = c;
    double done = 0;
    for (double t : ts) {
      if (!(t > 1e-9 && t < 1 - 1e-9)) continue;
      const double u = (t - done) / (1 - done);
      Bezier left, right;
      split_bezier(rest, u, left, right);
      pieces.push_back(left);
      rest = right;
      done = t;
    }
    pieces.push_back(rest);
  }
  auto dir = [](const Bezier& b) { return b.p[3].x > b.p[0].x ? 1 : b.p[3].x < b.p[0].x ? -1 : 0; };
  std::vector<std::vector<Bezier>> out;
  for (const Bezier& b : pieces) {
    if (out.empty() || dir(out.back().back()) != dir(b) || dir(b) == 0) out.emplace_back();
    out.back().push_back(b);
  }
  return out;
}

void grow(double& lo, double& hi, double v) { lo = std::min(lo, v), hi = std::max(hi, v); }

// ---- writing ----------------------------------------------------------------------------

// References as steps: zig(chain - expected) * 2 + reversed, where `expected` is one past the
// chain referred to before (0 at the start of a record), so a run of consecutive chains costs
// a byte each.
void put_refs(Out& o, const std::vector<ChainRef>& refs, int64_t& expected) {
  o.var(refs.size());
  for (const ChainRef& r : refs) {
    const int64_t d = int64_t(r.chain) - expected;
    o.var((uint64_t(d << 1) ^ uint64_t(d >> 63)) * 2 + (r.reversed ? 1 : 0));
    expected = int64_t(r.chain) + 1;
  }
}

void put_point(Out& o, const Quantizer& Q, const Point& p, int64_t& px, int64_t& py) {
  const int64_t x = Q.grid(p.x), y = Q.grid(p.y);
  o.zig(x - px), o.zig(y - py);
  px = x, py = y;
}

class Writer {
 public:
  explicit Writer(const Forest& f) : f_(f), Q_{file_grid_step(f.camera.half_height, f.tolerance)} {
    chains_ = f.chains;
  }

  // Chain references for every patch; patches without them get chains of their own.
  PatchRefs refs_of(const Patch& p) {
    PatchRefs r;
    auto valid = [&](const std::vector<ChainRef>& refs) {
      if (refs.empty()) return false;
      for (const ChainRef& c : refs)
        if (c.chain >= f_.chains.size()) return false;
      return true;
    };
    for (const Loop& l : p.boundary) {
      if (valid(l.chains)) {
        r.loops.push_back(l.chains);
      } else if (!l.segments.empty()) {
        std::vector<Bezier> segs = l.segments;
        segs.back().p[3] = segs.front().p[0];  // closed by construction
        std::vector<ChainRef> refs;
        for (std::vector<Bezier>& c : monotone_chains(segs)) {
          chains_.push_back(std::move(c));
          refs.push_back({uint32_t(chains_.size() - 1), false});
        }
        r.loops.push_back(std::move(refs));
      }
    }
    return r;
  }

  std::string encode() {
    std::vector<PatchRefs> add_refs, sub_refs;
    for (const Patch& p : f_.additive) add_refs.push_back(refs_of(p));
    for (const Patch& p : f_.subdivision) sub_refs.push_back(refs_of(p));
    // Snap the chains to the grid; the patches are rebuilt from the snapped chains.
    snap_chains(chains_, Q_.q);
    // Store them in the order the loops first walk them (so each mostly continues where the
    // one before ended, and a loop's references are mostly steps of one), and renumber the
    // references to match.
    {
      std::vector<const std::vector<ChainRef>*> loops;
      for (const std::vector<PatchRefs>* v : {&add_refs, &sub_refs})
        for (const PatchRefs& pr : *v)
          for (const auto& loop : pr.loops) loops.push_back(&loop);
      const std::vector<ChainRef> order = chain_storage_order(chains_.size(), loops);
      std::vector<ChainRef> where(chains_.size());
      std::vector<std::vector<Bezier>> stored;
      stored.reserve(chains_.size());
      for (uint32_t k = 0; k < order.size(); ++k) {
        where[order[k].chain] = {k, order[k].reversed};
        stored.push_back(oriented_chain(chains_, order[k]));
      }
      chains_ = std::move(stored);
      for (std::vector<PatchRefs>* v : {&add_refs, &sub_refs})
        for (PatchRefs& pr : *v)
          for (auto& loop : pr.loops)
            for (ChainRef& r : loop) r = {where[r.chain].chain, r.reversed != where[r.chain].reversed};
    }

    Out head;
    const CameraFrame& c = f_.camera;
    head.u8(uint8_t(c.projection)), head.u8(0), head.u8(0), head.u8(0);
    for (const double* v : {c.eye, c.forward, c.right, c.up})
      for (int k = 0; k < 3; ++k) head.f64(v[k]);
    head.f64(c.half_width), head.f64(c.half_height);
    head.u32(f_.image_width), head.u32(f_.image_height);
    head.f64(f_.tolerance), head.f64(f_.colour_tolerance);
    head.u32(f_.max_depth);
    head.colour64(f_.background);
    head.u32(uint32_t(f_.sphere_names.size())), head.u32(uint32_t(f_.nodes.size()));
    head.u32(uint32_t(f_.additive.size())), head.u32(uint32_t(f_.subdivision.size()));
    head.u32(quant_bits_for(f_)), head.u32(0);

    Out names;
    for (const std::string& s : f_.sphere_names) names.var(s.size()), names.b += s;
    Out nodes;
    for (const Node& n : f_.nodes) {
      nodes.var(uint64_t(int64_t(n.parent) + 1));
      for (size_t k = 0; k <= n.level; ++k) nodes.var(k < n.string.size() ? n.string[k] : 0);
      nodes.colour32(n.own);
    }
    Out chains;
    chains.var(chains_.size());
    int64_t px = 0, py = 0;  // each chain starts relative to where the previous one ended
    for (size_t c = 0; c < chains_.size(); ++c) {
      const auto& ch = chains_[c];
      // A straight chain (the polygon edges of a curve too short or too rough to fit) stores
      // only its segments' end points; a chain that starts where the one before ended does
      // not store its start.
      bool straight = true;
      for (const Bezier& b : ch) straight = straight && is_straight_on_grid(b, Q_.q);
      const bool continues = c > 0 && ch.front().p[0].x == chains_[c - 1].back().p[3].x &&
                             ch.front().p[0].y == chains_[c - 1].back().p[3].y;
      chains.var(4 * ch.size() + (straight ? 2 : 0) + (continues ? 1 : 0));
      if (!continues) put_point(chains, Q_, ch.front().p[0], px, py);
      for (const Bezier& b : ch)
        for (int k = straight ? 3 : 1; k < 4; ++k) put_point(chains, Q_, b.p[k], px, py);
    }
    Out add, sub;
    for (size_t i = 0; i < f_.additive.size(); ++i) put_record(add, payload(f_.additive[i], add_refs[i], false));
    contributions_ = flat_contributions(f_.additive, f_.nodes.size());
    // SUBP: the patches top of the page first, in compressed blocks of kBlockPatches, so a
    // streaming reader inflates one block at a time as it moves down the page.
    struct Entry {
      int64_t y0, y1;
      uint32_t index;
    };
    std::vector<Entry> index;
    std::vector<std::string> payloads;
    for (size_t i = 0; i < f_.subdivision.size(); ++i) {
      payloads.push_back(payload(f_.subdivision[i], sub_refs[i], true));
      const auto [y0, y1] = index_rows(f_.subdivision[i], sub_refs[i]);
      index.push_back({y0, y1, uint32_t(i)});
    }
    std::stable_sort(index.begin(), index.end(), [](const Entry& a, const Entry& b) { return a.y1 > b.y1; });
    for (size_t k = 0; k < index.size(); k += kBlockPatches) {
      Out raw;
      for (size_t j = k; j < std::min(index.size(), k + kBlockPatches); ++j) {
        const std::string& pl = payloads[index[j].index];
        raw.var(pl.size());
        raw.b += pl;
      }
      const std::string z = codec::deflate_payload(raw.b);
      sub.u32(uint32_t(z.size()));
      sub.u32(crc_of(z.data(), z.size()));
      sub.b += z;
    }
    Out yidx;
    yidx.var(index.size());
    // Entry j is record j % B of block j / B; y_max descending as deltas, the height, and the
    // patch number as a step from the previous one (0 when the list is already in y order).
    int64_t last_y1 = 0, last_index = -1;
    for (const Entry& e : index) {
      yidx.zig(e.y1 - last_y1), yidx.var(uint64_t(e.y1 - e.y0)), yidx.zig(int64_t(e.index) - last_index - 1);
      last_y1 = e.y1, last_index = e.index;
    }
    Out stat;
    const bool has_stat = !f_.build_stats.empty();
    if (has_stat) {
      stat.u32(uint32_t(f_.build_stats.size()));
      for (const BuildLevelStats& l : f_.build_stats)
        for (uint64_t v : {l.possible, l.traced, l.built, l.empty, l.pruned_area, l.pruned_contribution})
          stat.u64(v);
    }
    std::vector<std::pair<const char*, std::string>> sections = {
        {"HEAD", head.b},
        {"NAME", codec::deflate_payload(names.b)},
        {"NODE", codec::deflate_payload(nodes.b)},
        {"CHNS", codec::deflate_payload(chains.b)},
        {"ADDP", codec::deflate_payload(add.b)},
        {"SUBP", sub.b},
        {"YIDX", codec::deflate_payload(yidx.b)}};
    if (has_stat) sections.push_back({"STAT", stat.b});
    Out file;
    file.b.append(kMagic, 8);
    file.u32(kForestFileVersion);
    file.u32(uint32_t(sections.size()));
    uint64_t at = 16 + 24 * sections.size() + 4;
    for (const auto& [tag, data] : sections) {
      file.b.append(tag, 4);
      file.u32(crc_of(data.data(), data.size()));
      file.u64(at);
      file.u64(data.size());
      at += data.size();
    }
    file.u32(crc_of(file.b.data(), file.b.size()));
    for (const auto& s : sections) file.b += s.second;
    return file.b;
  }

 private:
  static void put_record(Out& o, const std::string& payload) {
    o.var(payload.size());
    o.b += payload;
  }

  // The y-index rows of a patch: the y extent of every control point of the geometry as a
  // reader rebuilds it (its derived box), rounded outwards to the grid.
  std::pair<int64_t, int64_t> index_rows(const Patch& p, const PatchRefs& r) const {
    double y0 = HUGE_VAL, y1 = -HUGE_VAL;
    for (const auto& l : r.loops)
      for (const Bezier& b : assemble_loop(chains_, l))
        for (const Point& q : b.p) grow(y0, y1, q.y);
    // An explicit mesh is stored on the grid; a tree's mesh is rebuilt exactly as it is.
    for (const CoonsPatch& c : p.colour.mesh)
      for (const Bezier& b : c.edges)
        for (const Point& q : b.p) grow(y0, y1, p.colour.tree.empty() ? Q_.snap(q).y : q.y);
    if (y0 > y1) y0 = y1 = 0;
    return {Q_.floor_grid(y0), Q_.ceil_grid(y1)};
  }

  std::string payload(const Patch& p, const PatchRefs& r, bool subdivision) {
    Out o;
    o.var(p.node);
    o.var(r.loops.size());
    int64_t expected = 0;
    for (const auto& l : r.loops) put_refs(o, l, expected);
    const bool flat = p.colour.tree.empty() && p.colour.mesh.empty();
    if (subdivision && flat) {
      const std::optional<Colour> d = derived_cell_colour(f_.nodes, f_.background, contributions_, p.node);
      if (d && d->r == p.colour.constant.r && d->g == p.colour.constant.g && d->b == p.colour.constant.b) {
        o.var(3);  // kind 3: flat, the colour follows from the additive tree
        return o.b;
      }
    }
    o.var(!p.colour.tree.empty() ? 2 : !p.colour.mesh.empty() ? 1 : 0);
    o.colour32(p.colour.constant);
    if (!p.colour.tree.empty()) {
      // Kind 2: the mesh's split tree, codes packed four to a byte, and its vertex colours
      // in fixed point (2^-12) as deltas.
      o.var(p.colour.tree.size());
      for (size_t k = 0; k < p.colour.tree.size(); k += 4) {
        uint8_t b = 0;
        for (size_t j = 0; j < 4 && k + j < p.colour.tree.size(); ++j) b |= uint8_t(p.colour.tree[k + j] << (2 * j));
        o.u8(b);
      }
      o.var(p.colour.tree_colours.size());
      int64_t prev[3] = {0, 0, 0};
      for (const Colour& c : p.colour.tree_colours) {
        const double v[3] = {c.r, c.g, c.b};
        for (int k = 0; k < 3; ++k) {
          const int64_t g = int64_t(std::llround(std::clamp(v[k], -1e6, 1e6) * kColourScale));
          o.zig(g - prev[k]);
          prev[k] = g;
        }
      }
    } else if (!p.colour.mesh.empty()) {
      o.var(p.colour.mesh.size());
      int64_t px = 0, py = 0;
      for (const CoonsPatch& c : p.colour.mesh) {
        put_point(o, Q_, c.edges[0].p[0], px, py);
        for (int e = 0; e < 4; ++e)
          for (int k = 1; k < (e == 3 ? 3 : 4); ++k) put_point(o, Q_, c.edges[e].p[k], px, py);
        for (const Colour& k : c.corners) o.colour32(k);
      }
    }
    return o.b;
  }

  const Forest& f_;
  std::vector<std::optional<Colour>> contributions_;
  Quantizer Q_;
  std::vector<std::vector<Bezier>> chains_;
};

}  // namespace

std::string encode_forest(const Forest& f) { return Writer(f).encode(); }

void write_forest_file(const Forest& forest, const std::string& path) {
  const std::string data = encode_forest(forest);
  OutputFile out(path);
  out.write(data.data(), data.size());
  out.commit();
}

namespace {

class MemoryBytes : public ByteSource {
 public:
  explicit MemoryBytes(std::string d) : d_(std::move(d)) {}
  uint64_t size() const override { return d_.size(); }
  void read(uint64_t off, size_t n, uint8_t* out) override { std::memcpy(out, d_.data() + off, n); }

 private:
  std::string d_;
};

class FileBytes : public ByteSource {
 public:
  explicit FileBytes(const std::string& path) : path_(path) {
    fp_ = std::fopen(path.c_str(), "rb");
    if (!fp_) throw InputError(path + ": cannot open: " + std::strerror(errno));
    struct stat st;
    if (fstat(fileno(fp_), &st) != 0 || !S_ISREG(st.st_mode)) {
      std::fclose(fp_);
      throw InputError(path + ": not a regular file");
    }
    size_ = uint64_t(st.st_size);
  }
  ~FileBytes() override { std::fclose(fp_); }
  uint64_t size() const override { return size_; }
  void read(uint64_t off, size_t n, uint8_t* out) override {
    if (fseeko(fp_, off_t(off), SEEK_SET) != 0 || std::fread(out, 1, n, fp_) != n)
      throw InputError(path_ + ": read failed at byte " + std::to_string(off));
  }

 private:
  std::string path_;
  std::FILE* fp_ = nullptr;
  uint64_t size_ = 0;
};

}  // namespace

std::unique_ptr<ByteSource> memory_bytes(std::string data) {
  return std::make_unique<MemoryBytes>(std::move(data));
}
std::unique_ptr<ByteSource> file_bytes(const std::string& path) {
  return std::make_unique<FileBytes>(path);
}

ForestFileReader::ForestFileReader(std::unique_ptr<ByteSource> bytes, std::string name)
    : bytes_(std::move(bytes)), name_(std::move(name)) {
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
  const uint32_t version = h.u32();
  if (version != kForestFileVersion)
    fail(8, "unsupported version " + std::to_string(version) + " (this reader knows version " +
                std::to_string(kForestFileVersion) + "; rebuild the forest with `catoptric build`)");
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

  // HEAD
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
  const uint32_t spheres = in.u32(), nodes = in.u32(), add = in.u32(), sub = in.u32();
  const uint32_t bits = in.u32();
  if (bits < 8 || bits > 48) in.fail("grid bits " + std::to_string(bits) + " outside 8..48");
  if (in.u32() != 0) in.fail("reserved field is not zero");
  quantum_ = 2 * c.half_height / std::ldexp(1.0, int(bits));
  // Every grid coordinate (|g| <= 2^50) must stay a finite, normal double, with room for the
  // arithmetic on it: a tiny half height made q zero, a huge one made coordinates infinite.
  if (!(quantum_ >= kMinGridStep) || quantum_ * double(codec::kMaxGridCoordinate) > kMaxCoordinate) {
    char q[32];
    std::snprintf(q, sizeof q, "%g", quantum_);
    in.fail(std::string("grid step 2h / 2^k = ") + q +
            " outside 1e-150..1e150 / 2^50 (h: half height, k: grid bits)");
  }
  in.end();

  // NAME
  {
    const SectionInfo& s = section("NAME");
    const std::string data = inflated_section("NAME");
    In nm(data, s.offset, name_ + ": section NAME (inflated)");
    if (spheres > data.size() / 2) nm.fail("sphere count " + std::to_string(spheres) + " exceeds the section");
    for (uint32_t k = 0; k < spheres; ++k) {
      const uint64_t len = nm.var();
      if (len == 0 || len > kMaxNameBytes) nm.fail("sphere name length " + std::to_string(len) + " outside 1..255");
      std::string nmv = nm.bytes(size_t(len));
      if (nmv.find('\0') != std::string::npos) nm.fail("NUL in a sphere name");
      header_.sphere_names.push_back(std::move(nmv));
    }
    nm.end();
  }
  // NODE
  {
    const SectionInfo& s = section("NODE");
    const std::string data = inflated_section("NODE");
    In nd(data, s.offset, name_ + ": section NODE (inflated)");
    if (nodes > data.size() / 14) nd.fail("node count " + std::to_string(nodes) + " exceeds the section");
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
        if (sp >= spheres) nd.fail("node " + std::to_string(k) + " names sphere " + std::to_string(sp));
        node.string.push_back(uint32_t(sp));
      }
      node.own = nd.colour32();
      header_.nodes.push_back(std::move(node));
    }
    nd.end();
  }
  // CHNS
  {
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
      if (segs > ch.left() / (straight ? 2 : 6)) ch.fail("count of chain segments exceeds the bytes left");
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
  }
  header_.chains = chains_;
  // STAT (optional)
  for (const SectionInfo& ss : sections_) {
    if (std::memcmp(ss.tag, "STAT", 4) != 0) continue;
    const std::string stat_bytes = section_bytes(ss);
    In st(stat_bytes, ss.offset, name_ + ": section STAT");
    const uint32_t levels = st.u32();
    if (levels > 17 || ss.length != 4 + 48ull * levels)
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
  // SUBP: walk the block headers (u32 length, u32 CRC); there must be exactly one block per
  // kBlockPatches patches (the last one holding the rest).
  const SectionInfo& ss = section("SUBP");
  {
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
      const uint64_t len = uint64_t(head[0]) | uint64_t(head[1]) << 8 | uint64_t(head[2]) << 16 | uint64_t(head[3]) << 24;
      if (len > end - at - 8) fail_at("block longer than the section");
      blocks_.push_back(at);
      at += 8 + len;
    }
    if (blocks_.size() != want)
      throw InputError(name_ + ": section SUBP at byte " + std::to_string(ss.offset) + ": " +
                       std::to_string(blocks_.size()) + " blocks for " + std::to_string(sub) + " patches (" +
                       std::to_string(want) + " expected)");
  }
  // YIDX
  {
    const SectionInfo& sy = section("YIDX");
    const std::string data = inflated_section("YIDX");
    In yi(data, sy.offset, name_ + ": section YIDX (inflated)");
    const uint64_t entries = yi.count(3, "index entries");
    if (entries != sub)
      yi.fail("index has " + std::to_string(entries) + " entries for " + std::to_string(sub) + " patches");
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
  subdivision_count_ = sub;
  additive_count_ = add;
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
    throw InputError(name_ + ": section " + std::string(s.tag) + " at byte " + std::to_string(s.offset) +
                     ": CRC mismatch");
  return data;
}

std::string ForestFileReader::inflated_section(const char* tag) {
  const SectionInfo& s = section(tag);
  return codec::inflate_payload(section_bytes(s), s.offset, name_ + ": section " + tag);
}

Patch ForestFileReader::decode_patch(const std::string& payload, uint64_t at, const std::string& where,
                                     bool subdivision) {
  In in(payload, at, where);
  Patch p;
  const uint64_t node = in.var();
  if (node >= header_.nodes.size())
    in.fail("patch names node " + std::to_string(node) + " of " + std::to_string(header_.nodes.size()));
  p.node = uint32_t(node);
  const double q = quantum_;
  uint64_t segments = 0;
  int64_t expected = 0;  // references are steps from one past the previous one
  auto refs = [&]() {
    const uint64_t nref = in.count(1, "chain references");
    if (nref == 0) in.fail("empty list of chain references");
    std::vector<ChainRef> out;
    for (uint64_t k = 0; k < nref; ++k) {
      const uint64_t v = in.var();
      const uint64_t z = v >> 1;
      const int64_t step = int64_t(z >> 1) ^ -int64_t(z & 1);
      const int64_t chain = expected + step;
      if (step > int64_t(chains_.size()) || step < -int64_t(chains_.size()) || chain < 0 ||
          uint64_t(chain) >= chains_.size())
        in.fail("reference to chain " + std::to_string(chain) + " of " + std::to_string(chains_.size()));
      out.push_back({uint32_t(chain), (v & 1) != 0});
      expected = chain + 1;
      segments += chains_[size_t(chain)].size();
    }
    if (segments > kMaxSegmentsPerPatch || segments_built_ + segments > kMaxSegmentsTotal)
      in.fail("patch assembles more segments than a forest may hold");
    return out;
  };
  const uint64_t loops = in.count(2, "loops");
  for (uint64_t k = 0; k < loops; ++k) {
    Loop l;
    l.chains = refs();
    l.segments = assemble_loop(chains_, l.chains);
    for (size_t s = 0; s < l.segments.size(); ++s) {
      const Point& a = l.segments[s].p[3];
      const Point& b = l.segments[(s + 1) % l.segments.size()].p[0];
      if (a.x != b.x || a.y != b.y) in.fail("loop is not closed: its chains do not join end to start");
    }
    p.boundary.push_back(std::move(l));
  }
  p.trapezoids = decompose_trapezoids(chains_, p.boundary);
  const uint64_t kind = in.var();
  if (kind > 3) in.fail("unknown colour mesh kind " + std::to_string(kind));
  if (kind == 3) {
    if (!subdivision) in.fail("an additive patch with a derived colour (kind 3 is for the subdivision)");
    const std::optional<Colour> c =
        derived_cell_colour(header_.nodes, header_.background, contributions(), p.node);
    if (!c) in.fail("derived colour, but a node on the path has no flat additive patch");
    p.colour.constant = *c;
  } else {
    p.colour.constant = in.colour32();
  }
  if (kind == 2) {
    const uint64_t ncodes = in.count(0, "mesh tree codes");
    if (ncodes == 0 || (ncodes + 3) / 4 > in.left()) in.fail("count of mesh tree codes exceeds the bytes left");
    for (uint64_t k = 0; k < ncodes; k += 4) {
      const uint8_t b = in.u8();
      for (uint64_t j = 0; j < 4 && k + j < ncodes; ++j) p.colour.tree.push_back(uint8_t((b >> (2 * j)) & 3));
    }
    const uint64_t ncol = in.count(3, "mesh vertex colours");
    int64_t prev[3] = {0, 0, 0};
    for (uint64_t k = 0; k < ncol; ++k) {
      double v[3];
      for (int j = 0; j < 3; ++j) {
        prev[j] += in.coordinate();
        if (prev[j] > codec::kMaxGridCoordinate || prev[j] < -codec::kMaxGridCoordinate) in.fail("colour out of range");
        v[j] = double(prev[j]) / kColourScale;
      }
      p.colour.tree_colours.push_back({v[0], v[1], v[2]});
    }
    std::string error;
    const uint64_t budget = kMaxSegmentsPerPatch > segments ? (kMaxSegmentsPerPatch - segments) / 4 : 0;
    if (!expand_mesh_tree(mesh_columns(p.trapezoids), p.colour.tree, p.colour.tree_colours, size_t(budget),
                          p.colour.mesh, &error))
      in.fail(error);
    segments += 4 * p.colour.mesh.size();
  }
  const uint64_t mesh = kind == 1 ? in.count(11 * 2 + 12, "Coons patches") : 0;
  if (kind == 1 && mesh == 0) in.fail("empty explicit mesh");
  int64_t px = 0, py = 0;
  auto point = [&]() { return in.delta_point(px, py, q); };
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
  in.end();
  segments_built_ += segments;
  fit_box_to_geometry(p);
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
    if (node >= out.size()) r.fail("patch names node " + std::to_string(node) + " of " + std::to_string(out.size()));
    const uint64_t loops = r.count(2, "loops");
    for (uint64_t l = 0; l < loops; ++l) {
      const uint64_t refs = r.count(1, "chain references");
      for (uint64_t j = 0; j < refs; ++j) (void)r.var();
    }
    const uint64_t kind = r.var();
    if (seen[node]) continue;
    seen[node] = true;
    if (kind == 0) out[node] = r.colour32();
  }
  in.end();
  contributions_ = std::move(out);
  return *contributions_;
}

namespace {

// Splits `count` records (varint length, payload) held in memory.
std::vector<std::string> split_records(const std::string& data, uint64_t base, const std::string& where,
                                       uint64_t count) {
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

bool ForestFileReader::matches_index(const Patch& p, const YIndexEntry& e) const {
  const Quantizer Q{quantum_};
  return Q.plane(Q.floor_grid(p.y_min)) == e.y_min && Q.plane(Q.ceil_grid(p.y_max)) == e.y_max;
}

const std::vector<std::string>& ForestFileReader::subdivision_block(uint64_t offset, uint64_t* next) {
  const SectionInfo& s = section("SUBP");
  const std::string where = name_ + ": section SUBP";
  const uint64_t end = s.offset + s.length;
  if (offset < s.offset || offset + 8 > end)
    throw InputError(where + " at byte " + std::to_string(offset) + ": truncated block");
  uint8_t head[8];
  bytes_->read(offset, 8, head);
  uint32_t len = 0, crc = 0;
  for (int k = 0; k < 4; ++k) len |= uint32_t(head[k]) << (8 * k), crc |= uint32_t(head[4 + k]) << (8 * k);
  if (len > end - offset - 8)
    throw InputError(where + " at byte " + std::to_string(offset) + ": block longer than the section");
  if (next) *next = offset + 8 + len;
  if (block_offset_ == offset) return block_;
  std::string z(len, '\0');
  bytes_->read(offset + 8, len, reinterpret_cast<uint8_t*>(z.data()));
  if (crc_of(z.data(), len) != crc)
    throw InputError(where + " at byte " + std::to_string(offset) + ": block CRC mismatch");
  const std::string raw = codec::inflate_payload(z, offset + 8, where + " block");
  In in(raw, offset + 8, where + " block (inflated)");
  // Every block holds kBlockPatches records but the last, which holds the rest.
  const size_t block = size_t(std::lower_bound(blocks_.begin(), blocks_.end(), offset) - blocks_.begin());
  if (block >= blocks_.size() || blocks_[block] != offset)
    throw InputError(where + " at byte " + std::to_string(offset) + ": not the start of a block");
  const size_t want = block + 1 < blocks_.size() ? kBlockPatches : subdivision_count_ - block * kBlockPatches;
  std::vector<std::string> records;
  while (in.left() > 0) {
    if (records.size() == want) in.fail("block holds more than its " + std::to_string(want) + " patches");
    const uint64_t n = in.var();
    if (n > in.left()) in.fail("patch record longer than the block");
    records.push_back(in.bytes(size_t(n)));
  }
  if (records.size() != want)
    in.fail("block holds " + std::to_string(records.size()) + " patches, expected " + std::to_string(want));
  block_ = std::move(records);
  block_offset_ = offset;
  return block_;
}

Forest ForestFileReader::read_all() {
  Forest f = header_;
  segments_built_ = 0;
  const SectionInfo& a = section("ADDP");
  const std::string add_where = name_ + ": section ADDP (inflated)";
  for (const std::string& r : split_records(inflated_section("ADDP"), a.offset, add_where, additive_count_))
    f.additive.push_back(decode_patch(r, a.offset, add_where, false));
  // The patches just decoded give the contributions derived colours sum: no second scan.
  if (!contributions_) contributions_ = flat_contributions(f.additive, header_.nodes.size());
  // SUBP: every block in turn; each record goes where its index entry says.
  const SectionInfo& s = section("SUBP");
  std::map<std::pair<uint64_t, uint32_t>, const YIndexEntry*> where_is;
  for (const YIndexEntry& e : y_index_) where_is[{e.offset, e.slot}] = &e;
  f.subdivision.resize(subdivision_count_);
  uint64_t at = s.offset, found = 0;
  while (at < s.offset + s.length) {
    uint64_t next = 0;
    const std::vector<std::string>& records = subdivision_block(at, &next);
    for (uint32_t k = 0; k < records.size(); ++k) {
      auto it = where_is.find({at, k});
      if (it == where_is.end())
        throw InputError(name_ + ": section SUBP at byte " + std::to_string(at) + ": patch " + std::to_string(k) +
                         " of the block is not in the y-index");
      const YIndexEntry& e = *it->second;
      Patch p = decode_patch(records[k], at, name_ + ": section SUBP patch " + std::to_string(e.index), true);
      if (!matches_index(p, e))
        throw InputError(name_ + ": section YIDX at byte " + std::to_string(section("YIDX").offset) +
                         ": entry for patch " + std::to_string(e.index) + " does not match the patch");
      f.subdivision[e.index] = std::move(p);
      ++found;
    }
    at = next;
  }
  if (found != subdivision_count_)
    throw InputError(name_ + ": section SUBP at byte " + std::to_string(s.offset) + ": holds " +
                     std::to_string(found) + " patches, the index " + std::to_string(subdivision_count_));
  return f;
}

Patch ForestFileReader::read_subdivision_patch(const YIndexEntry& e) {
  const std::vector<std::string>& records = subdivision_block(e.offset, nullptr);
  const std::string where = name_ + ": section SUBP";
  if (e.slot >= records.size())
    throw InputError(where + " at byte " + std::to_string(e.offset) + ": block has no patch " + std::to_string(e.slot));
  // A lazy reader streams the page: its assembly budget is per patch, not cumulative.
  segments_built_ = 0;
  Patch p = decode_patch(records[e.slot], e.offset, where + " patch " + std::to_string(e.index), true);
  if (!matches_index(p, e))
    throw InputError(where + " at byte " + std::to_string(e.offset) + ": patch box differs from its index entry");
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
