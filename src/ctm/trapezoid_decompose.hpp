// Decomposition of a polygonal region (outer loops and holes, no crossings) into the seed's
// curvilinear trapezoids: vertical sides, top and bottom each an x-monotone chain.
//
// Every loop is split at its x-extrema into x-monotone chains (vertical edges become the
// vertical sides). The chains' end abscissae cut the plane into slabs; in each slab the chains
// spanning it are sorted by height and paired bottom/top. A trapezoid grows across slab
// boundaries for as long as the same two chains bound it, so the count follows the number of
// x-extrema and chain ends, not the number of polygon vertices.
#pragma once

#include <vector>

#include "ctm/region.hpp"

namespace catoptric {

struct PolyTrapezoid {
  double x0, x1;
  std::vector<Vec2> bottom, top;  // x-monotone polylines from x0 to x1
};

// False when the loops are not a valid region (an odd number of chains over some slab); the
// trapezoids found up to then are still returned.
bool trapezoid_decompose(const std::vector<Polygon>& loops, std::vector<PolyTrapezoid>& out);

// Area under the region by trapezoids (tests: it must equal the polygon area).
double trapezoids_area(const std::vector<PolyTrapezoid>& traps);

}  // namespace catoptric
