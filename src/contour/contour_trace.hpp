// The general image-plane contour tracer: every connected component of a reflection region
// R(S0..Sn) (src/contour/reflection_field.hpp), traced and fitted with cubic Beziers.
//
// 1. Finding components: start points on every component's outline from a certified quadtree with
//    valley probes (src/contour/component_search.hpp).
// 2. Tracing: predictor (tangent step bent by the last step's curvature) - corrector (the
//    nearest membership change along the normal line, geometric search then bisection to
//    1e-15 of the window scale: no gradient, so grazing rims with their square-root gradient
//    cost nothing special). The step is halved when the tangent turns by more than
//    `max_turn` radians and grown when it turns little. Where the stage failing just outside
//    changes, the outline turns a corner onto the parent's outline (or the window):
//    `touches_parent_boundary`. A loop closes when a step passes over its starting point.
//    A walk that cannot progress (a cusp tip of a sliver along a rim) is completed tip to tip:
//    the other way from the start point, then across the sliver to its opposite outline.
//    Start points lying on a traced loop are dropped; every remaining one starts a new component.
// 3. Fitting: fit_cubic_chain (bezier_fit.hpp) within `eps`, corners kept where stages switch.
#pragma once

#include <string>
#include <vector>

#include "contour/reflection_field.hpp"
#include "core/contour_types.hpp"

namespace catoptric {

struct ContourOptions {
  // All lengths in image-plane units (the CLI converts fractions of the image height).
  double eps = 1e-4;           // Bezier tolerance
  double min_feature = 0.0;    // quadtree leaf size; 0 means eps
  double newton_tol = 0.0;     // Newton tolerance of the fitter's projection; 0: 1e-12 * scale
  double max_turn = 0.1;       // radians of tangent turn allowed per step
  size_t max_points = 100000;  // per component, a guard against a runaway trace
  bool fit_beziers = true;
};

struct TracedContour {
  ContourComponent component;
  std::vector<size_t> corners;  // indices into component.points where the active stage changes
  std::vector<int> stages;      // active stage of the piece starting at each point
};

struct ContourResult {
  std::vector<TracedContour> contours;
  std::vector<std::string> diagnostics;  // start points that could not be traced, runaway traces
  size_t quadtree_cells = 0;
  size_t start_points = 0;
  // Loops dropped because the region's membership contradicts the loops everywhere inside
  // them (an outline traced twice from two start points, which even-odd cancels).
  size_t dropped_loops = 0;
};

ContourResult trace_contours(const ReflectionField& field, const ContourOptions& options);

// Nearest point of the region's outline to p among the stages in `stages` (Newton projection
// onto each, keeping those that land on the outline, and the nearest crossing of one of those
// stages along the normal), or (NaN, NaN) when none does.
Vec2 project_to_outline(const ReflectionField& field, const std::vector<int>& stages, Vec2 p,
                        double tol);

}  // namespace catoptric
