// The nearest point of an open polyline to a query point: the projection a fit onto a
// polyline uses as "the curve" (methods/ctm/shared_chains.cpp).
#pragma once

#include <vector>

#include "core/vec.hpp"

namespace catoptric {

// The first segment, in order, at the least distance: a full scan.
Vec2 nearest_on_polyline(const std::vector<Vec2>& pts, Vec2 q);

// The same point for a polyline of at least two segments whose x is strictly monotone: a
// segment is no nearer than the gap between q.x and its x-range, so the scan starts at the
// segment over q.x and goes outwards only while that gap can still beat the best distance.
// Ties go to the first segment in order, as in the full scan, so the two agree exactly
// (tests/core/polyline_nearest_test.cpp checks it against the full scan).
Vec2 nearest_on_monotone_polyline(const std::vector<Vec2>& pts, Vec2 q);

}  // namespace catoptric
