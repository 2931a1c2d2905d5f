// Rendering methods selectable with `render --method`. Each renders a scene to a raster, row by
// row, into a RowSink. Each method lives in its own folder (rt/, ctm/, mpa/, mzm/, spa/); the
// one table of them is src/methods/registry/method_registry.cpp (docs/method-writers.md).
#pragma once

#include <string>
#include <vector>

#include "raster/pixel_render.hpp"
#include "scene/scene.hpp"

namespace catoptric {

struct RenderRequest {
  int width = 0, height = 0;  // raster size (same aspect as the scene)
  int spp = 1;                // N x N samples per pixel, for sampling methods
  int max_depth = -1;         // -1: the scene's
  int threads = 0;
  bool progress = false;
  double tol = 0;             // geometric tolerance in image-plane units; 0: the method's default
                              // (a quarter pixel of the output)
  std::string order = "exact";  // mpa: "exact" (radical-plane / per-piece) or "seed" (ch. 5 sort)
  std::string z = "ray";        // mzm: "ray" (distance along the mirror ray) or "seed" (from the
                                // mirror's centre, ch. 6)
};

struct RenderMethod {
  std::string name;
  std::string summary;
  void (*render)(const Scene& scene, const RenderRequest& request, RowSink& sink);
};

// Every method, rt first (src/methods/registry/method_registry.cpp).
const std::vector<RenderMethod>& render_methods();
const RenderMethod* find_render_method(const std::string& name);

}  // namespace catoptric
