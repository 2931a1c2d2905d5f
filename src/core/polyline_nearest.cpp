#include "core/polyline_nearest.hpp"

#include <algorithm>
#include <limits>

namespace catoptric {

Vec2 nearest_on_polyline(const std::vector<Vec2>& pts, Vec2 q) {
  Vec2 best = pts.front();
  double best_d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    const Vec2 p = nearest_on_segment(pts[i], pts[i + 1], q);
    const double e = dot(q - p, q - p);
    if (e < best_d) best_d = e, best = p;
  }
  return best;
}

Vec2 nearest_on_monotone_polyline(const std::vector<Vec2>& pts, Vec2 q) {
  return nearest_place_on_monotone_polyline(pts, q).point;
}

PolylinePlace nearest_place_on_monotone_polyline(const std::vector<Vec2>& pts, Vec2 q) {
  const size_t segs = pts.size() - 1;
  const bool up = pts.back().x > pts.front().x;
  // First segment whose far end is at or past q.x (in the direction x runs).
  size_t lo = 0, hi = segs - 1;
  while (lo < hi) {
    const size_t mid = (lo + hi) / 2;
    if (up ? pts[mid + 1].x < q.x : pts[mid + 1].x > q.x)
      lo = mid + 1;
    else
      hi = mid;
  }
  double best_d = std::numeric_limits<double>::infinity();
  PolylinePlace best{0, 0, pts.front()};
  auto gap = [&](size_t i) {
    const double x0 = std::min(pts[i].x, pts[i + 1].x), x1 = std::max(pts[i].x, pts[i + 1].x);
    const double g = q.x < x0 ? x0 - q.x : q.x > x1 ? q.x - x1 : 0.0;
    return g * g;
  };
  auto visit = [&](size_t i) {
    const double t = nearest_segment_parameter(pts[i], pts[i + 1], q);
    const Vec2 p = pts[i] + t * (pts[i + 1] - pts[i]);  // nearest_on_segment's point
    const double e = dot(q - p, q - p);
    if (e < best_d || (e == best_d && i < best.segment)) best_d = e, best = {i, t, p};
  };
  visit(lo);
  for (size_t i = lo; i-- > 0 && gap(i) <= best_d;) visit(i);
  for (size_t i = lo + 1; i < segs && gap(i) <= best_d; ++i) visit(i);
  return best;
}

}  // namespace catoptric
