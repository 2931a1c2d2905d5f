// The region R(S0 .. Sn) of a reflection string as a polygon Region, within a window.
//
// Level 0 with a bounded projection: the exact outline of the projected sphere (an ellipse),
// sampled adaptively until every chord is within `tol / 4` of it. Level 0 with an unbounded
// one (perspective, the sphere reaching behind the eye's plane: a hyperbola or parabola
// branch): the convex trace of the sphere's cone of eye rays, clipped to the window, from exact
// membership along rays out of an interior point. Otherwise: the components
// found by the contour tracer (src/contour/contour_trace.hpp), densified by projected midpoints
// until chords are within `tol / 4`. Where a traced contour follows the parent's outline (or
// the window) rather than the child's own contour, its points are pushed `tol` outwards: the
// CTM always intersects a child with its parent's visible region, so the child's outline
// there then comes exactly from the parent's polygon, with no sliver between two
// approximations of the same curve. A traced loop most of whose interior (on a 9 x 9
// grid of its box) lies outside the region is dropped: the tracer returned only the outer loop
// of a ring thinner than its quadtree leaf (a sphere on the eye-mirror axis behind the mirror).
#pragma once

#include <string>
#include <vector>

#include "region/region.hpp"
#include "scene/camera.hpp"
#include "scene/scene.hpp"

namespace catoptric {

struct RegionStats {
  size_t traced_components = 0;
  std::vector<std::string> diagnostics;  // from the tracer: components it could not trace
};

// `string` in string order (S0 first, Sn seen directly). `window` in image-plane coordinates.
Region reflection_region(const Scene& scene, const Camera& camera, const std::vector<int>& string,
                         const BBox2& window, const Grid& grid, double tol, RegionStats* stats);

// The outline of a sphere's projection, or an empty polygon when it is unbounded (the sphere
// reaches behind the eye's plane). Chord error at most `chord_tol`.
Polygon sphere_outline(const Camera& camera, const Sphere& sphere, double chord_tol);

}  // namespace catoptric
