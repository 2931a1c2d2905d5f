// The .cpf writer: one function per section, in the order docs/forest-format.md gives them.
#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "core/parallel_for.hpp"
#include "forest/file/file_layout.hpp"
#include "forest/file/forest_codec.hpp"
#include "forest/file/forest_file.hpp"
#include "io/output_file.hpp"

namespace catoptric::forest {

using codec::crc_of;
using codec::Out;
using layout::put_point;
using layout::Quantizer;

namespace {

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

void grow(double& lo, double& hi, double v) {
  lo = std::min(lo, v), hi = std::max(hi, v);
}

// The patch geometry as chain references, exactly as a reader rebuilds it.
struct PatchRefs {
  std::vector<std::vector<ChainRef>> loops;
};

class Writer {
 public:
  Writer(const Forest& f, int threads)
      : f_(f), Q_{file_grid_step(f.camera.half_height, f.tolerance)}, threads_(threads) {
    chains_ = f.chains;
  }

  // The patch records and the compressed sections are made on the worker threads, each into
  // its own slot, and put together in order: the file does not depend on the thread count.
  std::string encode() {
    prepare_chains();
    std::vector<std::string> add_payloads(f_.additive.size());
    parallel_for(f_.additive.size(), threads_,
                 [&](size_t i) { add_payloads[i] = payload(f_.additive[i], add_refs_[i], false); });
    Out add;
    for (const std::string& p : add_payloads) put_record(add, p);
    contributions_ = flat_contributions(f_.additive, f_.nodes.size());
    Out yidx;
    std::vector<std::string> blocks = subdivision_blocks(yidx);
    // Raw payloads to deflate: five sections, then SUBP's blocks.
    std::vector<std::string> raw = {names_section(), nodes_section(), chains_section(), std::move(add.b), yidx.b};
    const size_t first_block = raw.size();
    for (std::string& b : blocks) raw.push_back(std::move(b));
    std::vector<std::string> z(raw.size());
    parallel_for(raw.size(), threads_, [&](size_t k) { z[k] = codec::deflate_payload(raw[k]); });
    Out sub;
    for (size_t k = first_block; k < z.size(); ++k) {
      sub.u32(uint32_t(z[k].size()));
      sub.u32(crc_of(z[k].data(), z[k].size()));
      sub.b += z[k];
    }
    std::vector<std::pair<const char*, std::string>> sections = {
        {"HEAD", head_section()}, {"NAME", std::move(z[0])}, {"NODE", std::move(z[1])},
        {"CHNS", std::move(z[2])}, {"ADDP", std::move(z[3])}, {"SUBP", std::move(sub.b)},
        {"YIDX", std::move(z[4])}};
    if (!f_.build_stats.empty()) sections.push_back({"STAT", stat_section()});
    if (f_.shading) sections.push_back({"SHAD", shading_section(*f_.shading)});
    return assemble(sections);
  }

 private:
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

  // References of both views, the chains snapped to the grid (the patches are rebuilt from the
  // snapped chains) and stored in the order the loops first walk them (so each mostly
  // continues where the one before ended, and a loop's references are mostly steps of one),
  // the references renumbered to match.
  void prepare_chains() {
    for (const Patch& p : f_.additive) add_refs_.push_back(refs_of(p));
    for (const Patch& p : f_.subdivision) sub_refs_.push_back(refs_of(p));
    snap_chains(chains_, Q_.q);
    std::vector<const std::vector<ChainRef>*> loops;
    for (const std::vector<PatchRefs>* v : {&add_refs_, &sub_refs_})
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
    for (std::vector<PatchRefs>* v : {&add_refs_, &sub_refs_})
      for (PatchRefs& pr : *v)
        for (auto& loop : pr.loops)
          for (ChainRef& r : loop)
            r = {where[r.chain].chain, r.reversed != where[r.chain].reversed};
  }

  std::string head_section() const {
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
    head.u32(file_grid_bits(f_.camera.half_height, f_.tolerance)), head.u32(0);
    return head.b;
  }

  std::string names_section() const {
    Out names;
    for (const std::string& s : f_.sphere_names) names.var(s.size()), names.b += s;
    return names.b;
  }

  std::string nodes_section() const {
    Out nodes;
    for (const Node& n : f_.nodes) {
      nodes.var(uint64_t(int64_t(n.parent) + 1));
      for (size_t k = 0; k <= n.level; ++k) nodes.var(k < n.string.size() ? n.string[k] : 0);
      nodes.colour32(n.own);
    }
    return nodes.b;
  }

  std::string chains_section() const {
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
    return chains.b;
  }

  // SUBP: the patches top of the page first, in compressed blocks of kBlockPatches, so a
  // streaming reader inflates one block at a time as it moves down the page; YIDX: its index.
  // Returns the blocks' raw records (encode deflates them).
  std::vector<std::string> subdivision_blocks(Out& yidx) const {
    struct Entry {
      int64_t y0, y1;
      uint32_t index;
    };
    const size_t n = f_.subdivision.size();
    std::vector<Entry> index(n);
    std::vector<std::string> payloads(n);
    parallel_for(n, threads_, [&](size_t i) {
      payloads[i] = payload(f_.subdivision[i], sub_refs_[i], true);
      const auto [y0, y1] = index_rows(f_.subdivision[i], sub_refs_[i]);
      index[i] = {y0, y1, uint32_t(i)};
    });
    std::stable_sort(index.begin(), index.end(),
                     [](const Entry& a, const Entry& b) { return a.y1 > b.y1; });
    std::vector<std::string> blocks;
    for (size_t k = 0; k < index.size(); k += layout::kBlockPatches) {
      Out raw;
      for (size_t j = k; j < std::min(index.size(), k + layout::kBlockPatches); ++j)
        put_record(raw, payloads[index[j].index]);
      blocks.push_back(std::move(raw.b));
    }
    yidx.var(index.size());
    // Entry j is record j % B of block j / B; y_max descending as deltas, the height, and the
    // patch number as a step from the previous one (0 when the list is already in y order).
    int64_t last_y1 = 0, last_index = -1;
    for (const Entry& e : index) {
      yidx.zig(e.y1 - last_y1), yidx.var(uint64_t(e.y1 - e.y0)),
          yidx.zig(int64_t(e.index) - last_index - 1);
      last_y1 = e.y1, last_index = e.index;
    }
    return blocks;
  }

  std::string stat_section() const {
    Out stat;
    stat.u32(uint32_t(f_.build_stats.size()));
    for (const BuildLevelStats& l : f_.build_stats)
      for (uint64_t v :
           {l.possible, l.traced, l.built, l.empty, l.pruned_area, l.pruned_contribution})
        stat.u64(v);
    return stat.b;
  }

  std::string shading_section(const SceneShading& sh) const {
    Out o;
    o.u32(layout::kShadingPhong);
    o.f64(sh.ambient);
    o.u32(uint32_t(sh.lights.size()));
    for (const ShadingLight& l : sh.lights) {
      for (double v : l.direction) o.f64(v);
      o.colour64(l.colour);
    }
    for (size_t k = 0; k < f_.sphere_names.size(); ++k) {
      const ShadingSphere s = k < sh.spheres.size() ? sh.spheres[k] : ShadingSphere{};
      for (double v : s.centre) o.f64(v);
      o.f64(s.radius);
      o.colour64(s.colour);
      o.f64(s.reflectance), o.f64(s.diffuse), o.f64(s.specular), o.f64(s.shininess);
    }
    return o.b;
  }

  // Magic, version, the section table and its CRC, then the payloads back to back.
  static std::string assemble(const std::vector<std::pair<const char*, std::string>>& sections) {
    Out file;
    file.b.append(layout::kMagic, 8);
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

  std::string payload(const Patch& p, const PatchRefs& r, bool subdivision) const {
    Out o;
    o.var(p.node);
    o.var(r.loops.size());
    int64_t expected = 0;
    for (const auto& l : r.loops) layout::put_refs(o, l, expected);
    if (p.colour.exact_only)
      throw std::logic_error("forest writer: a patch made for the rasteriser alone has no mesh");
    const bool flat = p.colour.tree.empty() && p.colour.mesh.empty();
    if (subdivision && flat) {
      const std::optional<Colour> d =
          derived_cell_colour(f_.nodes, f_.background, contributions_, p.node);
      if (d && d->r == p.colour.constant.r && d->g == p.colour.constant.g &&
          d->b == p.colour.constant.b) {
        o.var(layout::kDerivedFlat);  // the colour follows from the additive tree
        return o.b;
      }
    }
    o.var(!p.colour.tree.empty()   ? layout::kMeshTree
          : !p.colour.mesh.empty() ? layout::kExplicitMesh
                                   : layout::kFlat);
    o.colour32(p.colour.constant);
    if (!p.colour.tree.empty()) {
      // The mesh's split tree and its vertex colours in fixed point as deltas.
      layout::put_tree_codes(o, p.colour.tree);
      layout::put_tree_colours(o, p.colour.tree_colours);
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
  std::vector<PatchRefs> add_refs_, sub_refs_;
  int threads_;  // the worker threads (0: all cores)
};

}  // namespace

std::string encode_forest(const Forest& f, int threads) {
  return Writer(f, threads).encode();
}

void write_forest_file(const Forest& forest, const std::string& path, int threads) {
  const std::string data = encode_forest(forest, threads);
  OutputFile out(path);
  out.write(data.data(), data.size());
  out.commit();
}

}  // namespace catoptric::forest
