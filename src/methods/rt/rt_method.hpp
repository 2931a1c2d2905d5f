// Method `rt`: the reference mirror ray tracer (thesis 2.2.2) with N x N stratified samples.
#pragma once

#include "methods/method.hpp"

namespace catoptric {

void render_raytrace(const Scene& scene, const RenderRequest& request, RowSink& sink);

}  // namespace catoptric
