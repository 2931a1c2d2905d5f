#include "common/paint_plan.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <numeric>
#include <tuple>

#include "common/chain_detour.hpp"
#include "common/coons_pieces.hpp"

namespace catoptric::drivers {

namespace {

using forest::Bezier;
using forest::ChainRef;
using forest::Forest;

constexpr int32_t kBackground = -1;  // the node "outside every sphere": the page

struct Use {
  uint32_t cell;
  bool reversed;
};

class Planner {
 public:
  Planner(const Forest& f, bool whole_fields, EstimatePaint estimates, double device_pixel)
      : f_(f),
        whole_fields_(whole_fields),
        pixel_pieces_(estimate_pixel_ratio(f, device_pixel) >= 1),
        estimates_(estimates) {}

  PaintPlan build() {
    std::string why = check_tree();
    if (!why.empty()) return per_cell(why);
    std::vector<uint32_t> order(f_.nodes.size());
    std::iota(order.begin(), order.end(), 0u);
    // An estimate goes right after its mirror: blended, so that what lies beneath it is its
    // mirror's field, and a later neighbour paints the boundary they share over both (its
    // shape takes its mirror's lips, shape()); flat, so that it is painted before the shapes
    // of its mirror's level that come later, whose edges then come over its edge and not under
    // it. Painted after the whole level, a blended estimate had painted its anti-aliased edge
    // over the neighbour's (3AL1 at depth 1: pixels 30/255 dark in rsvg), and the flat ones
    // left rsvg-convert's picture 0.188% over its floor instead of 0.113% (docs/drivers.md).
    // The blended ones first, so that a flat one's edge comes over theirs.
    blend_fills_ = plan_.phong && estimates_ != EstimatePaint::kFlat;
    blend_ = blend_fills_ && (estimates_ == EstimatePaint::kOverMirror || !pixel_pieces_);
    plan_.estimates_over_mirror = blend_;
    net_uses();
    for (uint32_t n = 0; n < f_.nodes.size(); ++n)
      for (uint32_t a : additive_of_[n])
        for (const forest::Loop& l : f_.additive[a].boundary)
          for (const ChainRef& r : l.chains)
            if (!borders_subtree(int32_t(n), r)) ++plan_.unmatched;
    auto key = [&](uint32_t n) {
      const uint32_t p = painted_after(n);
      return std::tuple(f_.nodes[p].level, p, p == n ? 0 : painted_as(n) != int32_t(n) ? 1 : 2);
    };
    std::stable_sort(order.begin(), order.end(),
                     [&](uint32_t a, uint32_t b) { return key(a) < key(b); });
    rank_.resize(order.size());
    for (uint32_t k = 0; k < order.size(); ++k) rank_[order[k]] = k;
    for (uint32_t chain = 0; chain < uses_.size(); ++chain) assign(chain);
    for (uint32_t node : order) shape(node);
    return std::move(plan_);
  }

 private:
  int32_t parent(int32_t n) const { return n < 0 ? kBackground : f_.nodes[size_t(n)].parent; }
  bool is_ancestor(int32_t a,
                   int32_t b) const {  // a is b or above it (the background is above all)
    for (int32_t x = b;; x = parent(x)) {
      if (x == a) return true;
      if (x < 0) return false;
    }
  }
  int32_t lowest_common(int32_t a, int32_t b) const {
    for (int32_t x = a; x >= 0; x = parent(x))
      if (is_ancestor(x, b)) return x;
    return kBackground;
  }

  // The painter's plan needs a planar subdivision on shared chains and an additive view whose
  // patches are exactly the nodes' subtrees of cells, flat cells in their node's one colour.
  std::string check_tree() {
    if (f_.chains.empty()) return "no shared chains";
    uses_.assign(f_.chains.size(), {});
    for (uint32_t i = 0; i < f_.subdivision.size(); ++i)
      for (const forest::Loop& l : f_.subdivision[i].boundary) {
        if (l.chains.empty()) return "a cell without chain references";
        for (const ChainRef& r : l.chains) uses_.at(r.chain).push_back({i, r.reversed});
      }
    additive_of_.assign(f_.nodes.size(), {});
    for (uint32_t i = 0; i < f_.additive.size(); ++i)
      additive_of_.at(f_.additive[i].node).push_back(i);
    colour_.assign(f_.nodes.size(), {});
    std::vector<char> known(f_.nodes.size(), 0);
    const auto contributions = forest::flat_contributions(f_.additive, f_.nodes.size());
    for (uint32_t n = 0; n < f_.nodes.size(); ++n)
      if (const auto c = forest::derived_cell_colour(f_.nodes, f_.background, contributions, n))
        colour_[n] = *c, known[n] = 1;
    const bool phong = f_.shading.has_value() && whole_fields_;
    for (const forest::Patch& cell : f_.subdivision) {
      if (!cell.colour.is_constant() && !whole_fields_)
        return "colour fields the driver paints per cell";
      if (additive_of_[cell.node].empty()) return "a cell whose node has no additive patch";
      if (!cell.colour.is_constant()) {
        plan_.phong = true;
        colour_[cell.node] = mean_colour(cell.colour);
      } else if (phong && !f_.is_estimate(cell.node)) {
        // A flat cell of a phong node (a piece too small for a mesh): the node is painted
        // with its field, which is exact there too.
        continue;
      } else {
        // A limb estimate has no derived colour in a phong forest: its first cell gives it.
        const forest::Colour& a = cell.colour.constant;
        if (!known[cell.node]) colour_[cell.node] = a, known[cell.node] = 1;
        const forest::Colour& b = colour_[cell.node];
        if (a.r != b.r || a.g != b.g || a.b != b.b)
          return "flat cells of one node in different colours";
      }
    }
    return {};
  }

  // What each chain separates. A cell whose loop runs along a chain and back (a spike, or a
  // slit the weld closed; methods/ctm/loop_weld.hpp) has no area on either side of it, so the
  // two uses cancel; so do two opposite uses by cells painted as one shape (a blended estimate
  // and its mirror, or two of its estimates: the chain lies inside what that shape paints).
  // What is left is a chain used once (the other side is the page, or cells that split it
  // elsewhere) or once from each side. A chain used otherwise (overlapping cells) is left
  // alone: it gets no detour and is not checked.
  void net_uses() {
    const auto cancel = [](std::vector<Use>& u, auto same) {
      for (size_t i = 0; i < u.size(); ++i)
        for (size_t j = i + 1; j < u.size(); ++j)
          if (u[i].reversed != u[j].reversed && same(u[i], u[j])) {
            u.erase(u.begin() + ptrdiff_t(j));
            u.erase(u.begin() + ptrdiff_t(i));
            i = size_t(-1);  // again from the start
            break;
          }
    };
    for (std::vector<Use>& u : uses_) {
      if (u.size() <= 2 && !(u.size() == 2 && u[0].reversed == u[1].reversed)) continue;
      cancel(u, [](const Use& a, const Use& b) { return a.cell == b.cell; });
      cancel(u, [&](const Use& a, const Use& b) {
        return painted_as(f_.subdivision[a.cell].node) == painted_as(f_.subdivision[b.cell].node);
      });
      if (u.size() > 2 || (u.size() == 2 && u[0].reversed == u[1].reversed)) {
        u.clear();
        ++plan_.irregular;
      }
    }
  }

  // Chain reference `r` of node n's additive loop runs with one of its cells inside n's subtree
  // on its left, the other (or the page) outside.
  bool borders_subtree(int32_t n, const ChainRef& r) const {
    if (uses_.at(r.chain).empty()) return true;  // irregular, or in no cell: not checked
    int inside = 0;
    for (const Use& u : uses_.at(r.chain))
      if (is_ancestor(n, int32_t(f_.subdivision[u.cell].node)))
        inside += u.reversed == r.reversed ? 1 : 2;
    return inside == 1;
  }

  // Which shapes replace the chain by its detour through the later-painted of its two cells.
  void assign(uint32_t chain) {
    const std::vector<Use>& u = uses_[chain];
    if (u.empty()) return;
    uint32_t owner = u[0].cell;
    int32_t other = kBackground;
    if (u.size() == 2) {
      const int32_t a = painted_as(f_.subdivision[u[0].cell].node),
                    b = painted_as(f_.subdivision[u[1].cell].node);
      if (a == b) return;  // between a blended estimate and its mirror, or two of its estimates
      const bool b_later =
          is_ancestor(a, b) || (!is_ancestor(b, a) && rank_[size_t(b)] > rank_[size_t(a)]);
      owner = b_later ? u[1].cell : u[0].cell;
      other = b_later ? a : b;
    }
    const int32_t n = painted_as(f_.subdivision[owner].node);
    if (other == parent(n)) return;  // a reflection over its mirror: drawn by the reflection alone
    // A limb estimate painted as its own shape is a piece of one of the build's pixels, often
    // thinner than a pixel and with its mirror's outline through it. Drawn at that size
    // (pixel_pieces_), a lip or a stop that ends inside such a piece ends in a pixel where the
    // piece has an edge against the page or a neighbour, and there what the lip painted shows
    // through that edge (viewers composite by coverage): 3AL1 flat-shaded at 512 x 326, 1.79% of
    // the pixels more than 16/255 off when composited exactly, 0.83% without (0.27% at depth 0;
    // VectorPaintPlan.AFlatProtein*). So two estimates of one mirror share their side, a pixel's
    // side, with no lip, and the mirror leaves the whole piece out where the piece draws the
    // outline (around(), not the midline). Drawn smaller, their sides cross device pixels and the
    // lips are needed (the molecule, built at 1024 x 640 and drawn at 512 wide: poppler +0.093%
    // over its floor with them, +0.105% without).
    const bool own_estimate = f_.is_estimate(uint32_t(n));
    if (own_estimate && other >= 0 && f_.is_estimate(uint32_t(other)) &&
        f_.cell_owner(uint32_t(other)) == f_.cell_owner(uint32_t(n)) && pixel_pieces_)
      return;
    const int32_t top = lowest_common(other, n);
    const bool lipped = other != kBackground && !is_ancestor(other, n);
    if (lipped)
      replace_[{other, chain}] = {owner, true};  // the earlier neighbour reaches under the owner
    // Shapes between would paint along the chain: they stop short of it, unless they are
    // painted before the neighbour whose lip then covers their edge (a reflection at its
    // mirror's limb beside a later sibling of the mirror: the mirror stopping short and the
    // sibling's lip ended on one midline, and where the reflection is thinner than a pixel the
    // two edges conflated through it).
    for (int32_t x = parent(n); x != top && x >= 0; x = parent(x))
      if (!lipped || rank_[size_t(x)] > rank_[size_t(other)])
        replace_[{x, chain}] = {
            owner, false,
            pixel_pieces_ && own_estimate && uint32_t(x) == f_.cell_owner(uint32_t(n))};
  }

  // The way around `cell` from the chain's first point to its last in its stored direction,
  // along the cell's other sides (so that a shape taking it leaves the whole cell out). Empty
  // unless the chain is the only side of the cell that borders anything but the cell's mirror
  // and the mirror's other estimates.
  std::vector<Bezier> around(uint32_t chain, uint32_t cell) const {
    const uint32_t mirror = f_.cell_owner(f_.subdivision[cell].node);
    for (const forest::Loop& l : f_.subdivision[cell].boundary) {
      const auto at = std::find_if(l.chains.begin(), l.chains.end(),
                                   [&](const ChainRef& r) { return r.chain == chain; });
      if (at == l.chains.end()) continue;
      std::vector<Bezier> rest;
      const size_t k0 = size_t(at - l.chains.begin());
      for (size_t k = 1; k < l.chains.size(); ++k) {
        const ChainRef& r = l.chains[(k0 + k) % l.chains.size()];
        if (r.chain == chain) return {};
        bool inner = !uses_[r.chain].empty();
        for (const Use& u : uses_[r.chain]) {
          const uint32_t x = f_.subdivision[u.cell].node;
          inner = inner && (u.cell == cell || x == mirror ||
                            (f_.is_estimate(x) && f_.cell_owner(x) == mirror));
        }
        if (!inner) return {};
        const std::vector<Bezier> part = forest::oriented_chain(f_.chains, r);
        rest.insert(rest.end(), part.begin(), part.end());
      }
      if (rest.empty()) return {};
      // rest runs from the chain's end (as the cell's loop takes it) back to its start.
      if (!at->reversed) {
        std::reverse(rest.begin(), rest.end());
        for (Bezier& b : rest) std::swap(b.p[0], b.p[3]), std::swap(b.p[1], b.p[2]);
      }
      return rest;
    }
    return {};
  }

  // The node whose shape draws a cell's boundaries: a blended estimate's cell counts as its
  // mirror's, which the estimate is painted over.
  int32_t painted_as(uint32_t node) const { return int32_t(blend_ ? f_.cell_owner(node) : node); }
  // The node it is painted right after: an estimate's mirror (blended or not), else itself.
  uint32_t painted_after(uint32_t node) const { return f_.cell_owner(node); }

  const std::vector<Bezier>& detour(uint32_t chain, uint32_t cell, bool round = false) {
    auto [it, fresh] = detours_.try_emplace({chain, cell, round});
    if (fresh) {
      if (round) it->second = around(chain, cell);
      if (it->second.empty()) it->second = chain_detour(f_.chains, chain, f_.subdivision[cell]);
      if (it->second.empty()) ++plan_.missing_detours;
    }
    return it->second;
  }

  void shape(uint32_t node) {
    if (additive_of_[node].empty()) return;
    PaintShape s;
    s.node = node;
    s.colour = colour_[node];
    s.flat = f_.is_estimate(node);
    s.paint_level = f_.nodes[painted_after(node)].level;
    if (s.flat && blend_fills_) {
      s.blend = true;
      s.blend_fills = forest::estimate_blend(s.colour, f_.nodes[node].own);
    }
    for (uint32_t a : additive_of_[node])
      for (const forest::Loop& l : f_.additive[a].boundary) {
        std::vector<Bezier> loop;
        for (const ChainRef& r : l.chains) {
          auto it = replace_.find({painted_as(node), r.chain});  // an estimate: its mirror's
          std::vector<Bezier> part = it == replace_.end()
                                         ? std::vector<Bezier>{}
                                         : detour(r.chain, it->second.cell, it->second.around);
          if (!part.empty()) ++(it->second.lip ? plan_.lips : plan_.stops);
          if (part.empty()) {
            part = forest::oriented_chain(f_.chains, r);
          } else if (r.reversed) {
            std::reverse(part.begin(), part.end());
            for (Bezier& b : part) std::swap(b.p[0], b.p[3]), std::swap(b.p[1], b.p[2]);
          }
          loop.insert(loop.end(), part.begin(), part.end());
        }
        if (!loop.empty()) s.loops.push_back(std::move(loop));
      }
    plan_.shapes.push_back(std::move(s));
  }

  PaintPlan per_cell(const std::string& why) {
    PaintPlan p;
    p.why_per_cell = why;
    for (const forest::Patch& cell : f_.subdivision) {
      PaintShape s;
      s.node = cell.node;
      s.paint_level = f_.nodes[cell.node].level;
      s.colour = cell.colour.constant;
      s.cell = &cell;
      for (const forest::Loop& l : cell.boundary)
        if (!l.segments.empty()) s.loops.push_back(l.segments);
      p.shapes.push_back(std::move(s));
    }
    return p;
  }

  const Forest& f_;
  const bool whole_fields_;
  const bool pixel_pieces_;  // the pieces are whole device pixels
  const EstimatePaint estimates_;
  bool blend_fills_ = false;                        // estimates get blend fills
  bool blend_ = false;                              // painted over their mirrors' shapes
  std::vector<std::vector<Use>> uses_;              // per chain: the cells whose loops use it
  std::vector<std::vector<uint32_t>> additive_of_;  // per node: its additive patches
  std::vector<forest::Colour> colour_;              // per node: its cells' colour
  std::vector<uint32_t> rank_;                      // per node: its place in the painting order
  struct Detour {
    uint32_t cell;  // the cell the detour runs through
    bool lip;       // reaching under it (else stopping short of the chain)
    bool around = false;  // stopping short of the whole cell (a mirror before its estimate)
  };
  std::map<std::pair<int32_t, uint32_t>, Detour> replace_;  // (node, chain) -> its replacement
  std::map<std::tuple<uint32_t, uint32_t, bool>, std::vector<Bezier>> detours_;
  PaintPlan plan_ = [] {
    PaintPlan p;
    p.painter = true;
    return p;
  }();
};

}  // namespace

void report_plan(const PaintPlan& p) {
  if (p.painter)
    std::fprintf(stderr,
                 "paint plan: %zu shapes in painter's order, %zu lips, %zu stops, %zu chains "
                 "without a detour, %zu irregular chains, %zu additive chains not on a cell%s\n",
                 p.shapes.size(), p.lips, p.stops, p.missing_detours, p.irregular, p.unmatched,
                 p.estimates_over_mirror ? ", limb estimates over their mirrors" : "");
  else
    std::fprintf(stderr, "paint plan: %zu cells one by one (%s)\n", p.shapes.size(),
                 p.why_per_cell.c_str());
}

// The limb estimates' pieces are pieces of the build's pixels; most are whole pixels (their
// width, taken at the 90th percentile: a curved piece's box is its control points', which may
// reach past the pixel). Drawn at that size or a whole number of times larger, their sides are
// device pixels' sides, where nothing is anti-aliased, and they need no lips between them.
int estimate_pixel_ratio(const Forest& f, double device_pixel) {
  if (!(device_pixel > 0)) return 0;
  std::vector<double> widths;
  for (const forest::Patch& p : f.subdivision)
    if (f.is_estimate(p.node)) widths.push_back(p.x_max - p.x_min);
  if (widths.empty()) return 0;
  const auto at = widths.begin() + ptrdiff_t(widths.size() * 9 / 10);
  std::nth_element(widths.begin(), at, widths.end());
  const double ratio = *at / device_pixel, k = std::round(ratio);
  return k >= 1 && std::abs(ratio - k) <= 0.02 * k ? int(k) : 0;
}

PaintPlan paint_plan(const Forest& forest, bool whole_fields, EstimatePaint estimates,
                     double device_pixel) {
  return Planner(forest, whole_fields, estimates, device_pixel).build();
}

}  // namespace catoptric::drivers
