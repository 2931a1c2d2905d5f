// The edges of closed polylines bucketed into horizontal strips, for many point queries against
// the same loops: a query looks only at the edges of the strips its rows meet instead of at every
// edge. An edge is listed in every strip its y-range meets, so a query gets exactly the answer of
// a pass over all edges (tests/core/loop_strips_test.cpp checks it against that pass).
// Used by the contour tracer (winding numbers and nearness of its traced loops) and by
// RegionLocator (point-in-region for the CTM's limb estimates, mpa and spa).
#pragma once

#include <vector>

#include "core/vec.hpp"

namespace catoptric {

class LoopStrips {
 public:
  struct Edge {
    Vec2 a, b;
  };
  LoopStrips() = default;
  // `loops`: closed polylines (the last point joins the first). `strip`: the strips' height;
  // at most `max_strips` of them (the height grows to fit).
  LoopStrips(const std::vector<std::vector<Vec2>>& loops, double strip,
             size_t max_strips = 1u << 16);
  bool empty() const { return strips_.empty(); }
  // The winding number of the loops about p: the sum of winding_crossing over the edges
  // (core/vec.hpp), so a point on an edge falls as that rule puts it.
  int winding(Vec2 p) const;
  // Calls visit(edge) for the edges of the strips that rows [y_lo, y_hi] meet (an edge may come
  // more than once) until it returns true; returns whether it did. Every edge whose y-range
  // meets [y_lo, y_hi] is among them.
  template <class Visit>
  bool any_edge(double y_lo, double y_hi, Visit&& visit) const;

 private:
  size_t strip_of(double y) const;  // clamped to the strips
  std::vector<std::vector<Edge>> strips_;
  double y0_ = 0, strip_ = 1;
};

template <class Visit>
bool LoopStrips::any_edge(double y_lo, double y_hi, Visit&& visit) const {
  if (strips_.empty()) return false;
  for (size_t k = strip_of(y_lo), end = strip_of(y_hi); k <= end; ++k)
    for (const Edge& e : strips_[k])
      if (visit(e)) return true;
  return false;
}

}  // namespace catoptric
