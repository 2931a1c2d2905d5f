#include "forest/trapezoids.hpp"

#include <algorithm>
#include <cmath>

namespace catoptric::forest {
namespace {

double cubic_y_at(const Bezier& c, double t) {
  const double s = 1 - t;
  return s * s * s * c.p[0].y + 3 * s * s * t * c.p[1].y + 3 * s * t * t * c.p[2].y + t * t * t * c.p[3].y;
}

// The segment of an x-increasing chain that holds x, or null past its end.
const Bezier* segment_at(const std::vector<Bezier>& chain, double x) {
  for (const Bezier& b : chain)
    if (b.p[3].x >= x) return &b;
  return nullptr;
}

// Height of an x-increasing chain at x (on the segment holding x).
double chain_y_at(const std::vector<Bezier>& chain, double x) {
  const Bezier* b = segment_at(chain, x);
  return b ? cubic_y_at(*b, segment_t_at_x(*b, x)) : chain.back().p[3].y;
}

// Bounds on chain_y_at(chain, x) from the first `halvings` of its bisection: the parameter it
// ends on lies in the search's [lo, hi], over which the cubic's height moves by at most
// 3 max |p[k+1].y - p[k].y| per unit of t; each evaluation of the cubic is within
// 1e-13 max |p[k].y| of the exact one (its rounding error is below 20 ulps of that).
struct HeightBounds {
  double lo, hi;
};
HeightBounds chain_y_bounds(const std::vector<Bezier>& chain, double x, int halvings) {
  const Bezier* b = segment_at(chain, x);
  if (!b) return {chain.back().p[3].y, chain.back().p[3].y};
  TAtXSearch s;
  narrow_t_at_x(*b, x, s, halvings);
  const double y = cubic_y_at(*b, s.lo);
  double slope = 0, size = 0;
  for (int k = 0; k < 4; ++k) {
    if (k < 3) slope = std::max(slope, std::fabs(b->p[k + 1].y - b->p[k].y));
    size = std::max(size, std::fabs(b->p[k].y));
  }
  const double slack = 3 * slope * (s.hi - s.lo) * 1.01 + 2e-13 * size;
  return {y - slack, y + slack};
}

// Halvings after which a slab's sides are first compared: t to 2^-12, which tells apart sides
// more than a thousandth of a segment's height apart. (Molecule at 512x320: 647 of 25 608 slabs
// need the heights then; 608 at 2^-16, 1 239 at 2^-8.)
constexpr int kOrderingHalvings = 12;

struct Side {
  ChainRef ref;                 // oriented left to right
  std::vector<Bezier> curve;    // the chain, left to right
  double x0, x1;
};

}  // namespace

std::vector<Trapezoid> decompose_trapezoids(const std::vector<std::vector<Bezier>>& chains,
                                            const std::vector<Loop>& loops) {
  std::vector<Side> sides;
  std::vector<double> xs;
  for (const Loop& l : loops)
    for (const ChainRef& r : l.chains) {
      if (r.chain >= chains.size() || chains[r.chain].empty()) continue;
      const std::vector<Bezier>& c = chains[r.chain];
      const double a = c.front().p[0].x, b = c.back().p[3].x;
      if (a == b) continue;  // vertical: a trapezoid side, not a top or bottom
      const ChainRef lr{r.chain, b < a};
      sides.push_back({lr, oriented_chain(chains, lr), std::min(a, b), std::max(a, b)});
      xs.push_back(sides.back().x0), xs.push_back(sides.back().x1);
    }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::vector<Trapezoid> out;
  std::vector<std::pair<size_t, size_t>> open_pairs, pairs;  // (bottom, top) sides
  std::vector<size_t> open_index;                            // out[] of each open pair
  std::vector<std::pair<double, size_t>> spanning;
  std::vector<std::pair<HeightBounds, size_t>> bounded;
  for (size_t i = 0; i + 1 < xs.size(); ++i) {
    const double a = xs[i], b = xs[i + 1], mid = 0.5 * (a + b);
    // The sides by height at the slab's middle (ties by index). Bounds on the heights settle
    // the order when they do not overlap, which is all but always; otherwise the heights.
    spanning.clear();
    bounded.clear();
    for (size_t s = 0; s < sides.size(); ++s)
      if (sides[s].x0 <= a && sides[s].x1 >= b) bounded.push_back({chain_y_bounds(sides[s].curve, mid, kOrderingHalvings), s});
    bool apart = std::all_of(bounded.begin(), bounded.end(),
                             [](const auto& h) { return std::isfinite(h.first.lo) && std::isfinite(h.first.hi); });
    if (apart)
      std::sort(bounded.begin(), bounded.end(), [](const auto& p, const auto& q) { return p.first.lo < q.first.lo; });
    for (size_t k = 0; apart && k + 1 < bounded.size(); ++k) apart = bounded[k].first.hi < bounded[k + 1].first.lo;
    for (const auto& [h, s] : bounded) spanning.push_back({apart ? h.lo : chain_y_at(sides[s].curve, mid), s});
    if (!apart) std::sort(spanning.begin(), spanning.end());
    pairs.clear();
    for (size_t k = 0; k + 1 < spanning.size(); k += 2) pairs.push_back({spanning[k].second, spanning[k + 1].second});
    std::vector<size_t> index(pairs.size());
    for (size_t k = 0; k < pairs.size(); ++k) {
      auto it = std::find(open_pairs.begin(), open_pairs.end(), pairs[k]);
      if (it != open_pairs.end() && out[open_index[size_t(it - open_pairs.begin())]].x1 == a) {
        index[k] = open_index[size_t(it - open_pairs.begin())];
        out[index[k]].x1 = b;
      } else {
        Trapezoid t;
        t.x0 = a, t.x1 = b;
        t.bottom_chains = {sides[pairs[k].first].ref};
        t.top_chains = {sides[pairs[k].second].ref};
        index[k] = out.size();
        out.push_back(std::move(t));
      }
    }
    open_pairs = pairs;
    open_index = index;
  }
  for (Trapezoid& t : out) {
    t.bottom = restrict_to_slab(chains, t.bottom_chains, t.x0, t.x1);
    t.top = restrict_to_slab(chains, t.top_chains, t.x0, t.x1);
  }
  return out;
}

}  // namespace catoptric::forest
