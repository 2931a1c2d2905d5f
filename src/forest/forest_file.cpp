#include "forest/forest_file.hpp"

#include <sys/stat.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "io/output_file.hpp"
#include "util/error.hpp"

namespace catoptric::forest {

namespace {

constexpr char kMagic[8] = {'\x89', 'C', 'P', 'F', '\r', '\n', '\x1a', '\n'};
constexpr uint32_t kMaxSections = 16;
constexpr size_t kHeadBytes = 184;
constexpr uint32_t kMaxNameBytes = 255;
constexpr size_t kYIndexEntryBytes = 32;
const char* const kRequired[] = {"HEAD", "NAME", "NODE", "ADDP", "SUBP", "YIDX"};

uint32_t crc_of(const void* data, size_t n) {
  uLong c = crc32(0L, Z_NULL, 0);
  const auto* p = static_cast<const Bytef*>(data);
  while (n > 0) {  // zlib takes uInt lengths
    const uInt chunk = uInt(std::min<size_t>(n, 1u << 30));
    c = crc32(c, p, chunk);
    p += chunk, n -= chunk;
  }
  return uint32_t(c);
}

// ---- writing ----------------------------------------------------------------------------

struct Out {
  std::string b;
  void u8(uint8_t v) { b.push_back(char(v)); }
  void u32(uint32_t v) {
    for (int k = 0; k < 4; ++k) b.push_back(char((v >> (8 * k)) & 255));
  }
  void i32(int32_t v) { u32(uint32_t(v)); }
  void u64(uint64_t v) {
    for (int k = 0; k < 8; ++k) b.push_back(char((v >> (8 * k)) & 255));
  }
  void f64(double v) {
    uint64_t u;
    std::memcpy(&u, &v, 8);
    u64(u);
  }
  void point(const Point& p) { f64(p.x), f64(p.y); }
  void colour(const Colour& c) { f64(c.r), f64(c.g), f64(c.b); }
};

// A chain: its first point, then p1 p2 p3 of every segment (the last p3 omitted when closed).
void put_chain(Out& o, const std::vector<Bezier>& segs, bool closed) {
  o.point(segs.front().p[0]);
  for (size_t k = 0; k < segs.size(); ++k) {
    o.point(segs[k].p[1]), o.point(segs[k].p[2]);
    if (!closed || k + 1 < segs.size()) o.point(segs[k].p[3]);
  }
}

void grow(double& lo, double& hi, double v) {
  lo = std::min(lo, v), hi = std::max(hi, v);
}

std::string patch_payload(const Patch& p) {
  // The stored box holds every control point, so a reader may trust it for culling.
  double x0 = p.x_min, x1 = p.x_max, y0 = p.y_min, y1 = p.y_max;
  auto hull = [&](const Bezier& b) {
    for (const Point& q : b.p) grow(x0, x1, q.x), grow(y0, y1, q.y);
  };
  for (const Loop& l : p.boundary)
    for (const Bezier& b : l.segments) hull(b);
  for (const Trapezoid& t : p.trapezoids) {
    for (const Bezier& b : t.bottom) hull(b);
    for (const Bezier& b : t.top) hull(b);
  }
  for (const CoonsPatch& c : p.colour.mesh)
    for (const Bezier& b : c.edges) hull(b);
  Out o;
  o.u32(p.node);
  o.f64(x0), o.f64(x1), o.f64(y0), o.f64(y1);
  uint32_t loops = 0;
  for (const Loop& l : p.boundary) loops += !l.segments.empty();
  o.u32(loops);
  for (const Loop& l : p.boundary) {
    if (l.segments.empty()) continue;
    o.u32(uint32_t(l.segments.size()));
    put_chain(o, l.segments, true);
  }
  uint32_t traps = 0;
  for (const Trapezoid& t : p.trapezoids) traps += !t.bottom.empty() && !t.top.empty();
  o.u32(traps);
  for (const Trapezoid& t : p.trapezoids) {
    if (t.bottom.empty() || t.top.empty()) continue;
    o.f64(t.x0), o.f64(t.x1);
    o.u32(uint32_t(t.bottom.size())), o.u32(uint32_t(t.top.size()));
    put_chain(o, t.bottom, false);
    put_chain(o, t.top, false);
  }
  o.colour(p.colour.constant);
  o.u32(uint32_t(p.colour.mesh.size()));
  for (const CoonsPatch& c : p.colour.mesh) {
    put_chain(o, {c.edges[0], c.edges[1], c.edges[2], c.edges[3]}, true);
    for (const Colour& k : c.corners) o.colour(k);
  }
  return o.b;
}

void put_record(Out& o, const std::string& payload) {
  o.u32(uint32_t(payload.size()));
  o.u32(crc_of(payload.data(), payload.size()));
  o.b += payload;
}

// ---- reading ----------------------------------------------------------------------------

class In {
 public:
  In(const std::string& data, uint64_t base, std::string where)
      : d_(reinterpret_cast<const uint8_t*>(data.data())),
        n_(data.size()),
        base_(base),
        where_(std::move(where)) {}
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError(where_ + " at byte " + std::to_string(base_ + pos_) + ": " + why);
  }
  size_t left() const { return n_ - pos_; }
  size_t pos() const { return pos_; }
  void need(size_t k, const char* what) const {
    if (k > left()) fail(std::string("truncated ") + what);
  }
  uint8_t u8() {
    need(1, "byte");
    return d_[pos_++];
  }
  uint32_t u32() {
    need(4, "integer");
    uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v |= uint32_t(d_[pos_ + k]) << (8 * k);
    pos_ += 4;
    return v;
  }
  uint64_t u64() {
    need(8, "integer");
    uint64_t v = 0;
    for (int k = 0; k < 8; ++k) v |= uint64_t(d_[pos_ + k]) << (8 * k);
    pos_ += 8;
    return v;
  }
  double f64() {
    const size_t at = pos_;
    const uint64_t u = u64();
    double v;
    std::memcpy(&v, &u, 8);
    if (!std::isfinite(v)) {
      pos_ = at;
      fail("number is not finite");
    }
    return v;
  }
  Point point() {
    const double x = f64();
    return {x, f64()};
  }
  Colour colour() {
    const double r = f64(), g = f64();
    return {r, g, f64()};
  }
  // A count of items of at least `min_bytes` each, checked against what is left.
  uint32_t count(size_t min_bytes, const char* what) {
    const size_t at = pos_;
    const uint32_t c = u32();
    if (min_bytes > 0 && c > left() / min_bytes) {
      pos_ = at;
      fail(std::string("count of ") + what + " (" + std::to_string(c) + ") exceeds the bytes left");
    }
    return c;
  }
  std::string bytes(size_t k) {
    need(k, "bytes");
    std::string s(reinterpret_cast<const char*>(d_ + pos_), k);
    pos_ += k;
    return s;
  }
  void end() const {
    if (left() != 0) fail(std::to_string(left()) + " unexpected bytes after the data");
  }

 private:
  const uint8_t* d_;
  size_t n_, pos_ = 0;
  uint64_t base_;
  std::string where_;
};

std::vector<Bezier> get_chain(In& in, uint32_t segs, bool closed) {
  std::vector<Bezier> out(segs);
  Point prev = in.point();
  const Point first = prev;
  for (uint32_t k = 0; k < segs; ++k) {
    out[k].p[0] = prev;
    out[k].p[1] = in.point(), out[k].p[2] = in.point();
    out[k].p[3] = closed && k + 1 == segs ? first : in.point();
    prev = out[k].p[3];
  }
  return out;
}

Patch get_patch(In& in, uint32_t node_count) {
  Patch p;
  p.node = in.u32();
  if (p.node >= node_count) {
    in.fail("patch names node " + std::to_string(p.node) + " of " + std::to_string(node_count));
  }
  p.x_min = in.f64(), p.x_max = in.f64(), p.y_min = in.f64(), p.y_max = in.f64();
  if (!(p.x_min <= p.x_max) || !(p.y_min <= p.y_max)) in.fail("patch bounding box is empty");
  auto inside = [&](const Bezier& b) {
    for (const Point& q : b.p)
      if (q.x < p.x_min || q.x > p.x_max || q.y < p.y_min || q.y > p.y_max)
        in.fail("control point outside the patch's bounding box");
  };
  const uint32_t loops = in.count(4 + 3 * 16, "loops");
  for (uint32_t k = 0; k < loops; ++k) {
    const uint32_t segs = in.count(48, "loop segments");
    if (segs == 0) in.fail("empty loop");
    Loop l{get_chain(in, segs, true)};
    for (const Bezier& b : l.segments) inside(b);
    p.boundary.push_back(std::move(l));
  }
  const uint32_t traps = in.count(16 + 8 + 2 * 64, "trapezoids");
  for (uint32_t k = 0; k < traps; ++k) {
    Trapezoid t;
    t.x0 = in.f64(), t.x1 = in.f64();
    if (!(t.x0 <= t.x1)) in.fail("trapezoid with x0 > x1");
    const uint32_t nb = in.count(48, "trapezoid segments");
    const uint32_t nt = in.u32();
    if (nb == 0 || nt == 0) in.fail("trapezoid with an empty side");
    if (nt > in.left() / 48) in.fail("count of trapezoid segments exceeds the bytes left");
    t.bottom = get_chain(in, nb, false);
    t.top = get_chain(in, nt, false);
    for (const Bezier& b : t.bottom) inside(b);
    for (const Bezier& b : t.top) inside(b);
    p.trapezoids.push_back(std::move(t));
  }
  p.colour.constant = in.colour();
  const uint32_t mesh = in.count(12 * 16 + 4 * 24, "Coons patches");
  for (uint32_t k = 0; k < mesh; ++k) {
    CoonsPatch c;
    const std::vector<Bezier> e = get_chain(in, 4, true);
    for (int j = 0; j < 4; ++j) c.edges[j] = e[j], inside(e[j]);
    for (Colour& col : c.corners) col = in.colour();
    p.colour.mesh.push_back(c);
  }
  in.end();
  return p;
}

}  // namespace

std::string encode_forest(const Forest& f) {
  Out head;
  const CameraFrame& c = f.camera;
  head.u8(uint8_t(c.projection)), head.u8(0), head.u8(0), head.u8(0);
  for (const double* v : {c.eye, c.forward, c.right, c.up})
    for (int k = 0; k < 3; ++k) head.f64(v[k]);
  head.f64(c.half_width), head.f64(c.half_height);
  head.u32(f.image_width), head.u32(f.image_height);
  head.f64(f.tolerance), head.f64(f.colour_tolerance);
  head.u32(f.max_depth);
  head.colour(f.background);
  head.u32(uint32_t(f.sphere_names.size())), head.u32(uint32_t(f.nodes.size()));
  head.u32(uint32_t(f.additive.size())), head.u32(uint32_t(f.subdivision.size()));

  Out names;
  for (const std::string& s : f.sphere_names) names.u32(uint32_t(s.size())), names.b += s;
  Out nodes;
  for (const Node& n : f.nodes) {
    nodes.i32(n.parent), nodes.u32(n.level);
    for (size_t k = 0; k <= n.level; ++k) nodes.u32(k < n.string.size() ? n.string[k] : 0);
    nodes.colour(n.own);
  }
  Out add, sub;
  for (const Patch& p : f.additive) put_record(add, patch_payload(p));
  std::vector<YIndexEntry> index;
  for (uint32_t i = 0; i < f.subdivision.size(); ++i) {
    const std::string payload = patch_payload(f.subdivision[i]);
    YIndexEntry e;
    std::memcpy(&e.y_min, payload.data() + 4 + 16, 8);  // the stored (grown) box
    std::memcpy(&e.y_max, payload.data() + 4 + 24, 8);
    e.offset = sub.b.size();  // relative for now
    e.index = i;
    index.push_back(e);
    put_record(sub, payload);
  }
  std::stable_sort(index.begin(), index.end(),
                   [](const YIndexEntry& a, const YIndexEntry& b) { return a.y_max > b.y_max; });

  // Optional STAT: per-level build statistics.
  Out stat;
  const bool has_stat = !f.build_stats.empty();
  if (has_stat) {
    stat.u32(uint32_t(f.build_stats.size()));
    for (const BuildLevelStats& l : f.build_stats)
      for (uint64_t v : {l.possible, l.traced, l.built, l.empty, l.pruned_area, l.pruned_contribution}) stat.u64(v);
  }
  const int count = has_stat ? 7 : 6;
  const char* tags[7] = {kRequired[0], kRequired[1], kRequired[2], kRequired[3], kRequired[4], kRequired[5], "STAT"};
  const std::string* payloads[7] = {&head.b, &names.b, &nodes.b, &add.b, &sub.b, nullptr, &stat.b};
  const uint64_t table_end = 16 + 24 * uint64_t(count) + 4;
  uint64_t offsets[7], at = table_end;
  for (int k = 0; k < 5; ++k) offsets[k] = at, at += payloads[k]->size();
  offsets[5] = at;
  Out yidx;
  yidx.u32(uint32_t(index.size()));
  for (const YIndexEntry& e : index) {
    yidx.f64(e.y_min), yidx.f64(e.y_max), yidx.u64(offsets[4] + e.offset), yidx.u32(e.index),
        yidx.u32(0);
  }
  payloads[5] = &yidx.b;
  offsets[6] = offsets[5] + yidx.b.size();

  Out file;
  file.b.append(kMagic, 8);
  file.u32(kForestFileVersion);
  file.u32(uint32_t(count));
  for (int k = 0; k < count; ++k) {
    file.b.append(tags[k], 4);
    file.u32(crc_of(payloads[k]->data(), payloads[k]->size()));
    file.u64(offsets[k]);
    file.u64(payloads[k]->size());
  }
  file.u32(crc_of(file.b.data(), file.b.size()));
  for (int k = 0; k < count; ++k) file.b += *payloads[k];
  return file.b;
}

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
    fail(8, "unsupported version " + std::to_string(version) + " (this reader knows version 1)");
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
  {
    const SectionInfo& s = section("HEAD");
    const std::string head_bytes = section_bytes(s);
    In in(head_bytes, s.offset, name_ + ": section HEAD");
    if (s.length != kHeadBytes) in.fail("length " + std::to_string(s.length) + ", expected 184");
    CameraFrame& c = header_.camera;
    const uint8_t proj = in.u8();
    if (proj > 1) in.fail("unknown projection " + std::to_string(proj));
    c.projection = Projection(proj);
    in.bytes(3);
    for (double* v : {c.eye, c.forward, c.right, c.up})
      for (int k = 0; k < 3; ++k) v[k] = in.f64();
    c.half_width = in.f64(), c.half_height = in.f64();
    if (!(c.half_width > 0) || !(c.half_height > 0))
      in.fail("image plane half-size must be positive");
    header_.image_width = in.u32(), header_.image_height = in.u32();
    if (header_.image_width < 1 || header_.image_height < 1 || header_.image_width > (1u << 20) ||
        header_.image_height > (1u << 20))
      in.fail("image size outside 1..1048576");
    header_.tolerance = in.f64(), header_.colour_tolerance = in.f64();
    if (header_.tolerance < 0 || header_.colour_tolerance < 0) in.fail("negative tolerance");
    header_.max_depth = in.u32();
    header_.background = in.colour();
    const uint32_t spheres = in.u32(), nodes = in.u32(), add = in.u32(), sub = in.u32();
    in.end();
    // NAME
    const SectionInfo& sn = section("NAME");
    const std::string name_bytes = section_bytes(sn);
    In nm(name_bytes, sn.offset, name_ + ": section NAME");
    if (spheres > sn.length / 5)
      nm.fail("sphere count " + std::to_string(spheres) + " exceeds the section");
    for (uint32_t k = 0; k < spheres; ++k) {
      const uint32_t len = nm.u32();
      if (len == 0 || len > kMaxNameBytes)
        nm.fail("sphere name length " + std::to_string(len) + " outside 1..255");
      std::string name = nm.bytes(len);
      if (name.find('\0') != std::string::npos) nm.fail("NUL in a sphere name");
      header_.sphere_names.push_back(std::move(name));
    }
    nm.end();
    // NODE
    const SectionInfo& sd = section("NODE");
    const std::string node_bytes = section_bytes(sd);
    In nd(node_bytes, sd.offset, name_ + ": section NODE");
    if (nodes > sd.length / 36)
      nd.fail("node count " + std::to_string(nodes) + " exceeds the section");
    header_.nodes.reserve(nodes);
    for (uint32_t k = 0; k < nodes; ++k) {
      Node node;
      node.parent = int32_t(nd.u32());
      node.level = nd.u32();
      if (node.parent < -1 || node.parent >= int64_t(k))
        nd.fail("node " + std::to_string(k) + " has parent " + std::to_string(node.parent) +
                " (a parent must come before its child)");
      const uint32_t want = node.parent < 0 ? 0 : header_.nodes[node.parent].level + 1;
      if (node.level != want)
        nd.fail("node " + std::to_string(k) + " has level " + std::to_string(node.level) +
                ", expected " + std::to_string(want));
      if (node.level >= nd.left() / 4) nd.fail("node string longer than the section");
      for (uint32_t j = 0; j <= node.level; ++j) {
        const uint32_t s = nd.u32();
        if (s >= spheres)
          nd.fail("node " + std::to_string(k) + " names sphere " + std::to_string(s));
        node.string.push_back(s);
      }
      node.own = nd.colour();
      header_.nodes.push_back(std::move(node));
    }
    nd.end();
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
    // Patch counts against their sections (8-byte record header + at least 40 bytes each).
    for (auto [tag, count] : {std::pair{"ADDP", add}, {"SUBP", sub}}) {
      const SectionInfo& sp = section(tag);
      if (count > sp.length / 48)
        throw InputError(name_ + ": section " + tag + " at byte " + std::to_string(sp.offset) +
                         ": patch count " + std::to_string(count) + " exceeds the section");
    }
    // YIDX
    const SectionInfo& sy = section("YIDX");
    const SectionInfo& ss = section("SUBP");
    const std::string index_bytes = section_bytes(sy);
    In yi(index_bytes, sy.offset, name_ + ": section YIDX");
    const uint32_t entries = yi.count(kYIndexEntryBytes, "index entries");
    if (entries != sub)
      yi.fail("index has " + std::to_string(entries) + " entries for " + std::to_string(sub) +
              " patches");
    std::vector<bool> seen(entries, false);
    for (uint32_t k = 0; k < entries; ++k) {
      YIndexEntry e;
      e.y_min = yi.f64(), e.y_max = yi.f64(), e.offset = yi.u64(), e.index = yi.u32();
      yi.u32();
      if (!(e.y_min <= e.y_max)) yi.fail("index entry with y_min > y_max");
      if (e.offset < ss.offset || e.offset >= ss.offset + ss.length)
        yi.fail("index entry points outside section SUBP");
      if (e.index >= entries || seen[e.index])
        yi.fail("index entry with a bad or repeated patch number");
      if (k > 0 && e.y_max > y_index_.back().y_max)
        yi.fail("index not sorted by y_max, highest first");
      seen[e.index] = true;
      y_index_.push_back(e);
    }
    yi.end();
    subdivision_count_ = sub;
    additive_count_ = add;
  }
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

namespace {

// Reads `count` records from a section held in memory; `offsets` gets each record's start.
std::vector<Patch> get_records(const std::string& data, uint64_t base, const std::string& where,
                               uint32_t count, uint32_t nodes, std::vector<uint64_t>* offsets) {
  In in(data, base, where);
  std::vector<Patch> out;
  out.reserve(count);
  for (uint32_t k = 0; k < count; ++k) {
    if (offsets) offsets->push_back(base + in.pos());
    const uint32_t len = in.u32(), crc = in.u32();
    if (len > in.left()) in.fail("patch record " + std::to_string(k) + " longer than the section");
    const uint64_t at = base + in.pos();
    const std::string payload = in.bytes(len);
    if (crc_of(payload.data(), len) != crc)
      in.fail("patch record " + std::to_string(k) + " CRC mismatch");
    In p(payload, at, where + " patch " + std::to_string(k));
    out.push_back(get_patch(p, nodes));
  }
  in.end();
  return out;
}

}  // namespace

Forest ForestFileReader::read_all() {
  Forest f = header_;
  const SectionInfo& a = section("ADDP");
  f.additive = get_records(section_bytes(a), a.offset, name_ + ": section ADDP", additive_count_,
                           uint32_t(f.nodes.size()), nullptr);
  const SectionInfo& s = section("SUBP");
  std::vector<uint64_t> offsets;
  f.subdivision = get_records(section_bytes(s), s.offset, name_ + ": section SUBP",
                              subdivision_count_, uint32_t(f.nodes.size()), &offsets);
  for (const YIndexEntry& e : y_index_) {
    const Patch& p = f.subdivision[e.index];
    if (e.offset != offsets[e.index] || e.y_min != p.y_min || e.y_max != p.y_max)
      throw InputError(name_ + ": section YIDX at byte " + std::to_string(section("YIDX").offset) +
                       ": entry for patch " + std::to_string(e.index) +
                       " does not match the patch");
  }
  return f;
}

Patch ForestFileReader::read_subdivision_patch(const YIndexEntry& e) {
  const SectionInfo& s = section("SUBP");
  const std::string where = name_ + ": section SUBP";
  const uint64_t end = s.offset + s.length;
  if (e.offset + 8 > end)
    throw InputError(where + " at byte " + std::to_string(e.offset) + ": truncated patch record");
  uint8_t head[8];
  bytes_->read(e.offset, 8, head);
  uint32_t len = 0, crc = 0;
  for (int k = 0; k < 4; ++k)
    len |= uint32_t(head[k]) << (8 * k), crc |= uint32_t(head[4 + k]) << (8 * k);
  if (len > end - e.offset - 8)
    throw InputError(where + " at byte " + std::to_string(e.offset) +
                     ": patch record longer than the section");
  std::string payload(len, '\0');
  bytes_->read(e.offset + 8, len, reinterpret_cast<uint8_t*>(payload.data()));
  if (crc_of(payload.data(), len) != crc)
    throw InputError(where + " at byte " + std::to_string(e.offset) +
                     ": patch record CRC mismatch");
  In in(payload, e.offset + 8, where + " patch " + std::to_string(e.index));
  Patch p = get_patch(in, uint32_t(header_.nodes.size()));
  if (p.y_min != e.y_min || p.y_max != e.y_max)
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
