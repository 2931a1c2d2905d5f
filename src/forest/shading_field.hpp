// The exact colour field of a phong forest's node, from the forest alone (its camera and the
// SHAD section's shading model): the eye ray through an image point is forced through the
// node's chain of spheres (Sn, ..., S0) and shaded with the spec's model at every hit, as
// src/region/chain_shading.hpp does for the CTM (tested equal there), so drivers can paint a
// node's field anywhere instead of sampling its colour mesh.
//
// Beyond the region where the chain really hits every sphere, the field goes on continuously:
// a ray that misses a sphere "hits" it at its point of closest approach (the grazing limit).
// Painters need that just outside a region, under the neighbour that is drawn over it.
#pragma once

#include <cstdint>

#include "forest/forest.hpp"

namespace catoptric::forest {

// The node's total colour at image-plane point (x, y): the chain's terms plus, below
// max_depth, the escaping mirror ray's background. Needs forest.shading.
Colour shading_field(const Forest& forest, uint32_t node, double x, double y);

}  // namespace catoptric::forest
