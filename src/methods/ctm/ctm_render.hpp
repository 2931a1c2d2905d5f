// `render --method ctm`: build the forest, then rasterise its planar subdivision with exact
// area coverage (the raster driver's band renderer), straight into a raster file.
#pragma once

#include "methods/ctm/ctm_build.hpp"
#include "methods/method.hpp"

namespace catoptric {

// Renders through the CTM at the request's size (options without a pixel are fitted to it:
// fit_to_output); `stats` receives the build's statistics if given.
void render_ctm(const Scene& scene, const RenderRequest& request, const CtmOptions& options,
                RowSink& sink, CtmResult* stats = nullptr);

}  // namespace catoptric
