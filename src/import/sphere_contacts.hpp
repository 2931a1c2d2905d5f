// Which spheres touch, and how far a common scale can go before any do. The engine needs
// disjoint spheres (|c1 - c2| > r1 + r2, shared/spec/scene-format.md).
#pragma once

#include <vector>

#include "core/vec.hpp"

namespace catoptric::import {

struct Contact {
  int a, b;  // a < b
  double distance;
};

// Every pair whose gap |c_a - c_b| - (r_a + r_b) is at most gap_fraction * min(r_a, r_b): with
// gap_fraction 0, the pairs that touch or intersect. Uses a cell list: linear in the number
// of spheres when the radii are alike (atoms, beads).
std::vector<Contact> find_contacts(const std::vector<Vec3>& centres,
                                   const std::vector<double>& radii, double gap_fraction = 0.0);

// Radii are `scale * unit_radii[i]` (unit radii: van der Waals radii). The largest scale up to
// `scale` at which every pair keeps a gap of at least gap_fraction * the smaller radius, and
// the pair that limits it (limit.a < 0 when `scale` itself already does).
struct ScaleLimit {
  double scale;
  Contact limit{-1, -1, 0.0};
};
ScaleLimit largest_scale(const std::vector<Vec3>& centres, const std::vector<double>& unit_radii,
                         double scale, double gap_fraction);

}  // namespace catoptric::import
