// The nearest point of a segment or an open polyline to a query point: the projection a fit
// onto a polyline uses as "the curve" (methods/ctm/shared_chains.cpp), and the distances the
// contour tracers measure to their chords.
#pragma once

#include <algorithm>
#include <vector>

#include "core/vec.hpp"

namespace catoptric {

// The parameter in [0, 1] of the point of segment [a, b] nearest q (0 for a segment of no
// length): that point is a + t (b - a).
inline double nearest_segment_parameter(Vec2 a, Vec2 b, Vec2 q) {
  const Vec2 d = b - a;
  const double len2 = dot(d, d);
  return len2 > 0 ? std::clamp(dot(q - a, d) / len2, 0.0, 1.0) : 0.0;
}

// The point of segment [a, b] nearest q (a for a segment of no length).
inline Vec2 nearest_on_segment(Vec2 a, Vec2 b, Vec2 q) { return a + nearest_segment_parameter(a, b, q) * (b - a); }

// Distance from p to segment [a, b].
inline double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  return length(nearest_on_segment(a, b, p) - p);
}

// The first segment, in order, at the least distance: a full scan.
Vec2 nearest_on_polyline(const std::vector<Vec2>& pts, Vec2 q);

// The same point for a polyline of at least two segments whose x is strictly monotone: a
// segment is no nearer than the gap between q.x and its x-range, so the scan starts at the
// segment over q.x and goes outwards only while that gap can still beat the best distance.
// Ties go to the first segment in order, as in the full scan, so the two agree exactly
// (tests/core/polyline_nearest_test.cpp checks it against the full scan).
Vec2 nearest_on_monotone_polyline(const std::vector<Vec2>& pts, Vec2 q);

// The same, with where it lies: segment [pts[segment], pts[segment + 1]] at parameter t.
struct PolylinePlace {
  size_t segment = 0;
  double t = 0;
  Vec2 point{0, 0};
};
PolylinePlace nearest_place_on_monotone_polyline(const std::vector<Vec2>& pts, Vec2 q);

}  // namespace catoptric
