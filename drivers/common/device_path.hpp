// A loop of the forest's cubics as a vector driver writes it: mapped to the device, each cubic
// that is a straight line to within the output's precision written as a line, and each run of
// such lines along one straight line written as one. The limb estimates' flat pieces and the
// trapezoid sides are such runs (a third of five-balls' cubics at 2048 px).
//
// Tolerance: with `tol` in device units, the written loop is within `tol` of the forest's
// (Hausdorff distance). A cubic whose two control points lie within tol/2 of its chord and
// project between its ends lies, by the convex hull property, within tol/2 of the chord, and
// the chord within tol/2 of the curve (the curve runs from one end to the other, so it passes
// every point of the chord at a distance no greater). A run of chords whose inner vertices lie
// within tol/16 of the segment from its first point to its last, and project onto it in order,
// is within tol/16 of that segment, and the segment of it. Together within tol.
//
// Shared boundaries stay shared: whether a cubic is straight depends on the cubic alone (and
// not on its direction), so two loops that share a chain write the same lines for it. Only the
// merging of runs depends on the neighbours, which is why it is held to tol/16: two shapes that
// meet along a run differ by at most tol/8 there.
#pragma once

#include <cstddef>
#include <vector>

#include "common/vector_page.hpp"
#include "forest/forest.hpp"

namespace catoptric::drivers {

struct DeviceSegment {
  bool line = false;          // a line to `end`; else a cubic through c1, c2 to `end`
  forest::Point c1, c2, end;  // device units
};

struct DeviceLoop {
  forest::Point start;  // the loop starts and ends here
  std::vector<DeviceSegment> segments;
};

// Cubic q (device units) is straight within `tol`: both control points lie within tol of the
// chord and project between its ends, so the curve lies within tol of the chord.
bool is_straight(const forest::Point (&q)[4], double tol);

// The tolerance a driver may spend on its paths: an eighth of the forest's own (the file format
// rounds points by as much, docs/forest-format.md; the CTM's boundaries are within 3/4 of it of
// the true curves, docs/ctm.md, so the sum stays within the forest's tolerance), in device
// units, and at least `floor` (the device's precision; also for a forest of tolerance 0).
double path_tolerance(const forest::Forest& f, const VectorPage& page, double floor);

// The closed loop b[0..n) on the device, within `tol` device units of it (see above). Where the
// loop has a line, it starts at a corner, so no run of lines is split by the loop's start.
DeviceLoop device_loop(const VectorPage& page, const forest::Bezier* b, size_t n, double tol);

}  // namespace catoptric::drivers
