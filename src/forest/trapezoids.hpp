// The canonical decomposition of a patch into the thesis's curvilinear trapezoids, computed from
// its boundary's shared chains. Every chain is x-monotone, so the chains' end abscissae cut
// the patch into vertical slabs in which the chains spanning a slab do not cross: sorted by
// height at the slab's middle and paired bottom/top, they bound the trapezoids. A trapezoid
// grows across slab boundaries for as long as the same two chains bound it.
//
// The file does not store trapezoids: writer and reader both derive them with this function,
// so every reader gets the same ones (docs/forest-format.md).
#pragma once

#include <vector>

#include "forest/forest.hpp"

namespace catoptric::forest {

// Trapezoids of the region bounded by `loops` (each with its chain references set). Loops
// without references contribute nothing.
std::vector<Trapezoid> decompose_trapezoids(const std::vector<std::vector<Bezier>>& chains,
                                            const std::vector<Loop>& loops);

}  // namespace catoptric::forest
