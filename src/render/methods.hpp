// The registry of rendering methods selectable with `render --method`. Each renders a scene
// to a raster, row by row, into a RowSink.
#pragma once

#include <string>
#include <vector>

#include "render/pixel_render.hpp"
#include "scene/scene.hpp"

namespace catoptric {

struct RenderRequest {
  int width = 0, height = 0;  // raster size (same aspect as the scene)
  int spp = 1;                // N x N samples per pixel, for sampling methods
  int max_depth = -1;         // -1: the scene's
  int threads = 0;
  bool progress = false;
};

struct RenderMethod {
  std::string name;
  std::string summary;
  void (*render)(const Scene& scene, const RenderRequest& request, RowSink& sink);
};

const std::vector<RenderMethod>& render_methods();
const RenderMethod* find_render_method(const std::string& name);

// Method `rt`.
void render_raytrace(const Scene& scene, const RenderRequest& request, RowSink& sink);

}  // namespace catoptric
