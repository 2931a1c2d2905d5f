#include "methods/shared/region_method.hpp"

#include <algorithm>

namespace catoptric {

double default_region_tol(const Scene& scene, const PixelGrid& output) {
  const double half_height = Camera(scene).half_height();
  return std::min(quarter_pixel_tol(half_height, scene.height), quarter_pixel_tol(half_height, output.height));
}

MethodSetup method_setup(const Scene& scene, const RenderRequest& req) {
  const Camera cam(scene);
  MethodSetup m;
  m.pixels = PixelGrid(req.width, req.height, cam.half_width(), cam.half_height());
  m.tol = req.tol > 0 ? req.tol : default_region_tol(scene, m.pixels);
  m.max_depth = req.max_depth >= 0 ? req.max_depth : scene.max_depth;
  m.pixel = m.pixels.pixel_extent();
  return m;
}

TreeOptions tree_options(const MethodSetup& setup, const RenderRequest& req, bool exact_siblings,
                         const char* label) {
  TreeOptions opt;
  opt.tol = setup.tol;
  opt.max_depth = setup.max_depth;
  opt.pixel = setup.pixel;
  opt.exact_siblings = exact_siblings;
  opt.threads = req.threads;
  opt.progress = req.progress;
  opt.label = label;
  return opt;
}

}  // namespace catoptric
