#include "methods/rt/rt_method.hpp"

#include "methods/rt/raytrace.hpp"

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

}  // namespace catoptric
