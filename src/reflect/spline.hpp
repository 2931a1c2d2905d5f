// The basic reflection of sphere S in mirror sphere O by the thesis's spline approximation
// (section 4.3.3): S's silhouette, as the mirror sees it, is represented by cubic Bezier
// control points in space; each control point is reflected into the image plane through
// mirror_point (its mirror point on O, projected by the camera), and the reflected control
// points are the image-plane cubic. Segments are subdivided (new key points on the true
// silhouette) until every cubic is within eps of the true contour.
//
// The silhouette: a point T of S is on it when the mirror ray reaching T (from its mirror
// point M(T) = mirror_point(eye, T)) is tangent to S there, (T - C) . (T - M(T)) = 0. It is
// found on each meridian of S about the reflected ray to S's centre C, starting from the
// tangent cone of S from that ray's mirror point (the thesis's "silhouette of the sphere"). The
// curve is not a circle: a fixed circle (any virtual eye) leaves an error that subdivision
// cannot remove, so the key points are solved on the true silhouette.
//
// Two ways of reflecting a segment: `reflect_tangents = false` is the thesis's literal scheme
// (reflect the four 3-D control points); the reflected cubic then converges only like h^2
// under subdivision (mapping control points commutes with the Bezier map only to second
// order). `reflect_tangents = true` reflects the end points and the end tangents (by
// differentiating the reflection along the silhouette): h^4, far fewer segments.
//
// Not handled: a reflection that reaches O's outline (S partly in O's shadow, crescents and
// annuli) and S's centre in O's shadow; these fail with a diagnostic (the numerical algorithm,
// src/reflect/level1.hpp, handles them).
#pragma once

#include <string>
#include <vector>

#include "core/contour_types.hpp"
#include "reflect/level1.hpp"

namespace catoptric {

struct SplineOptions {
  double eps = 1e-4;              // image-plane units
  bool reflect_tangents = false;  // false: the thesis's reflected control points
  int initial_segments = 4;
  int max_depth = 18;      // subdivision levels per initial segment
  int error_samples = 17;  // per cubic, projected onto the true contour
};

struct SplineResult {
  bool ok = false;
  std::string diagnostic;      // why not ok
  ContourComponent component;  // points: the reflected key points (on the true contour)
  double max_error = 0;        // largest sampled distance of the chain to the true contour
  size_t mirror_point_calls = 0;
};

SplineResult level1_spline(const Level1Reflection& geometry, const SplineOptions& options);

// The shared-interface form (cross-checks): empty when the method does not apply.
std::vector<ContourComponent> level1_contour_spline(const Scene& scene, int reflected, int mirror,
                                                    double eps);

}  // namespace catoptric
