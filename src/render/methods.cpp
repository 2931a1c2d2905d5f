#include "render/methods.hpp"

#include "render/raytrace.hpp"

namespace catoptric {

void render_raytrace(const Scene& scene, const RenderRequest& req, RowSink& sink) {
  const RayTracer tracer(scene, req.max_depth);
  const Camera& cam = tracer.camera();
  const PixelGrid grid(req.width, req.height, cam.half_width(), cam.half_height());
  SampleOptions opt;
  opt.width = req.width;
  opt.height = req.height;
  opt.spp = req.spp;
  opt.threads = req.threads;
  opt.progress = req.progress;
  opt.label = "rt";
  sample_image(grid, opt, [&](double x, double y) { return tracer.shade_point(x, y); }, sink);
}

const std::vector<RenderMethod>& render_methods() {
  static const std::vector<RenderMethod> methods = {
      {"rt", "reference mirror ray tracer (seed 2.2.2), N x N stratified samples with --spp", render_raytrace},
  };
  return methods;
}

const RenderMethod* find_render_method(const std::string& name) {
  for (const RenderMethod& m : render_methods())
    if (m.name == name) return &m;
  return nullptr;
}

}  // namespace catoptric
