// Cubic Bezier flattening with a stated tolerance, shared by every driver that needs polylines
// (the rasteriser, plotters without curves).
//
// A cubic B(t) is cut into n equal parameter steps. Linear interpolation over a step of length
// 1/n deviates from the curve by at most max|B''| / (8 n²), and max|B''| <= 6 max(|P0 - 2P1 + P2|,
// |P1 - 2P2 + P3|), so n = ceil(sqrt(0.75 M / tolerance)) keeps every point of the polyline within
// `tolerance` of the curve (in the units of the control points). n is capped at kMaxSteps so a
// hostile curve cannot stall a driver; the cap is reached only by curves longer than ~10^8
// tolerances, far outside any device.
#pragma once

#include <vector>

#include "forest/forest.hpp"

namespace catoptric::raster {

inline constexpr int kMaxFlattenSteps = 1 << 16;

// Number of line pieces flatten_cubic uses for `b` at `tolerance`.
int flatten_steps(const forest::Bezier& b, double tolerance);

// Appends the polyline of `b` without its first point (so chains append seamlessly); the last
// point appended is exactly b.p[3].
void flatten_cubic(const forest::Bezier& b, double tolerance, std::vector<forest::Point>& out);

// A closed loop as a closed polyline: first point repeated at the end.
void flatten_loop(const forest::Loop& loop, double tolerance, std::vector<forest::Point>& out);

}  // namespace catoptric::raster
