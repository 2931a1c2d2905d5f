// From the CTM's regions to the forest drivers see (src/forest/forest.hpp): camera, nodes,
// the additive tree and the planar subdivision, each patch with its boundary loops and its
// curvilinear trapezoids.
#pragma once

#include "methods/ctm/ctm_build.hpp"
#include "forest/forest.hpp"

namespace catoptric {

forest::Forest ctm_to_forest(const Scene& scene, const CtmResult& ctm);

}  // namespace catoptric
