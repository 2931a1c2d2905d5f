// From the CTM's regions to the forest drivers see (src/forest/forest.hpp): camera, nodes,
// the additive tree and the planar subdivision, each patch with its boundary loops and its
// curvilinear trapezoids.
#pragma once

#include "methods/ctm/ctm_build.hpp"
#include "forest/forest.hpp"

namespace catoptric {

// `threads`: worker threads for the patches (0: all cores); the forest does not depend on it.
forest::Forest ctm_to_forest(const Scene& scene, const CtmResult& ctm, int threads = 0);

}  // namespace catoptric
