// Makes the patches' polygons share their vertices where they share boundary, as the shared
// chains (shared_chains.hpp) assume.
//
// The CTM's regions come from Clipper on one integer grid, and most neighbours share their
// vertices exactly. Where they do not, the shared chains store the boundary once from each side,
// and the vector drivers' painter's plan sees two boundaries against the page instead of one
// between two cells: no lip, and the two fills conflate in every viewer. The case found: a limb
// estimate's pixel cut from its mirror's cell along a sibling's outline. The cut's new vertex
// lies on the sibling's edge (within Clipper's rounding, a grid step), but the sibling's polygon
// does not have it (a T-junction). On 3AL1 at depth 1 such boundaries left pixels up to 60/255
// dark in rsvg-convert and Chromium (docs/drivers.md, "Seams where estimates meet a sibling").
//
// weld_loops: vertices within `eps` of each other become one (the least in (x, y) order), and a
// vertex within `eps` of another loop's edge, strictly between its ends, is inserted into that
// edge. Nothing moves by more than `eps`. A loop that would fall below three vertices is left
// as it was.
#pragma once

#include <vector>

#include "region/region.hpp"

namespace catoptric {

struct WeldStats {
  size_t welded = 0;    // vertices moved onto another within eps
  size_t inserted = 0;  // vertices inserted into another loop's edge
};

// `loops`: every polygon of the forest's patches; `bucket`: the side of the spatial index's
// squares (about an edge's length; any positive value is correct).
WeldStats weld_loops(const std::vector<Polygon*>& loops, double eps, double bucket, int threads);

}  // namespace catoptric
