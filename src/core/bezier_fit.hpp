// Fitting a chain of cubic Beziers to a curve known through points on it and a projection
// onto it. Shared by the contour tracer (src/contour/) and the level-1 methods (src/reflect/).
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "core/bezier.hpp"
#include "core/vec.hpp"

namespace catoptric {

// Maps a point near the curve to the nearest point on it (e.g. a Newton projection onto the
// zero set of a field). When it cannot project it should return a non-finite point (NaN):
// the fitter then counts that sample as out of tolerance and splits (returning the argument
// unchanged would count as zero error).
using ProjectToCurve = std::function<Vec2(Vec2)>;

// Fits cubics through `points_on_curve` (ordered along the curve; for a closed curve the last
// point is NOT repeated). The chain is G1 at every joint except at the indices in `corners`
// (where the curve has a true corner, e.g. where a contour meets its parent's outline).
//
// Tolerance: every cubic is sampled at 33 parameters and each sample is projected onto the
// true curve with `project_to_curve`; a cubic whose largest sample-to-curve distance exceeds
// `eps` (same units as the points) is split, new curve points being created by projecting the
// cubic's midpoint when the input points run out. So the result is within eps of the curve at
// every sample; between samples the error is bounded by the cubic's smoothness (segments are
// short against their curvature radius), which tests/contour/contour_fit_test.cpp checks with
// an independent oracle. A closed result joins up: last.p[3] == first.p[0].
//
// Each cubic's arms are fitted by least squares to the points between its ends, whose
// parameters are moved to their nearest points on the cubic by Newton steps (Schneider's
// reparameterisation). A cubic out of tolerance is split at its middle point (`fewest` false,
// a few projections per cubic), or (`fewest`) each cubic is taken as far along the points as
// it can go within eps: a fifth fewer cubics on random ellipse arcs
// (ContourFit.FewestCubicsStayWithinEpsAndTakeFewer), for a logarithmic number of fits per
// cubic (the forest's shared chains, whose projection is cheap).
CubicChain fit_cubic_chain(const std::vector<Vec2>& points_on_curve, bool closed, double eps,
                           const ProjectToCurve& project_to_curve,
                           const std::vector<size_t>& corners = {}, bool fewest = false);

// Largest distance from `samples_per_cubic` samples of each cubic to the curve, measured
// through `project_to_curve` (the error measure fit_cubic_chain controls).
double chain_error(const CubicChain& chain, const ProjectToCurve& project_to_curve,
                   int samples_per_cubic = 33);

}  // namespace catoptric
