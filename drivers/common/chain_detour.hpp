// A detour of a boundary chain through the cell on one side of it: a path with the chain's two
// end points that runs inside the cell, halfway between the chain and the cell's opposite side
// (the midline of the cell's trapezoids along the chain). A painter's shape that replaces the
// chain by its detour reaches into the cell (a lip under the cell's own paint) or stops short
// of it, so that the chain itself is anti-aliased by one paint only (docs/drivers.md).
#pragma once

#include <vector>

#include "forest/forest.hpp"

namespace catoptric::drivers {

// The detour of chain `chain` through `cell` (a patch whose boundary uses the chain), from the
// chain's first point to its last in the chain's stored direction. Empty when there is none:
// a vertical chain (no trapezoid has it as a side), or trapezoids that do not cover the
// chain's whole x range.
std::vector<forest::Bezier> chain_detour(const std::vector<std::vector<forest::Bezier>>& chains,
                                         uint32_t chain, const forest::Patch& cell);

}  // namespace catoptric::drivers
