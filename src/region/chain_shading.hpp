// Exact colour at an image point inside a known reflection: the eye ray is forced through the
// node's chain (Sn, ..., S0) and shaded with the spec's model at every hit, as the ray tracer
// would, but without searching for the nearest sphere.
#pragma once

#include <vector>

#include "core/ray.hpp"
#include "scene/camera.hpp"
#include "scene/scene.hpp"

namespace catoptric {

struct ChainColour {
  Rgb own{0.0};      // S0's term times the product of the mirrors' reflectances
  Rgb total{0.0};    // the sum over the whole chain plus the escape term
  Rgb escape{0.0};   // product of all reflectances (S0's too) times background, below max_depth
};

// `string` in string order (S0 first). False where the forced chain misses a sphere. `mirror`,
// if given, is set to S0's mirror ray: the ray forced_mirror_ray gives (the same operations),
// so that a caller who needs both follows the chain once.
bool chain_colour(const Scene& scene, const Camera& camera, const std::vector<int>& string,
                  int max_depth, double x, double y, ChainColour& out, Ray* mirror = nullptr);

}  // namespace catoptric
