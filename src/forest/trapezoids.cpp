#include "forest/trapezoids.hpp"

#include <algorithm>

namespace catoptric::forest {
namespace {

double cubic_y_at(const Bezier& c, double t) {
  const double s = 1 - t;
  return s * s * s * c.p[0].y + 3 * s * s * t * c.p[1].y + 3 * s * t * t * c.p[2].y + t * t * t * c.p[3].y;
}

// Height of an x-increasing chain at x (on the segment holding x).
double chain_y_at(const std::vector<Bezier>& chain, double x) {
  for (const Bezier& b : chain) {
    if (b.p[3].x < x) continue;
    return cubic_y_at(b, segment_t_at_x(b, x));
  }
  return chain.back().p[3].y;
}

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
  for (size_t i = 0; i + 1 < xs.size(); ++i) {
    const double a = xs[i], b = xs[i + 1], mid = 0.5 * (a + b);
    spanning.clear();
    for (size_t s = 0; s < sides.size(); ++s)
      if (sides[s].x0 <= a && sides[s].x1 >= b) spanning.push_back({chain_y_at(sides[s].curve, mid), s});
    std::sort(spanning.begin(), spanning.end());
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
