// The one table of rendering methods. Add a method here: name, one-line summary, function.
#include "methods/spa/spa.hpp"
#include "methods/mpa/mpa.hpp"
#include "methods/mzm/mzm.hpp"
#include "methods/ctm/ctm_render.hpp"
#include "methods/method.hpp"
#include "methods/rt/rt_method.hpp"

namespace catoptric {
namespace {

void render_ctm_method(const Scene& scene, const RenderRequest& req, RowSink& sink) {
  CtmOptions opt;
  opt.tol = req.tol;
  opt.threads = req.threads;
  render_ctm(scene, req, opt, sink);
}

}  // namespace

const std::vector<RenderMethod>& render_methods() {
  static const std::vector<RenderMethod> methods = {
      {"rt", "reference mirror ray tracer (seed 2.2.2), N x N stratified samples with --spp",
       render_raytrace},
      {"ctm", "curvilinear trapezoid method (seed ch. 8): forest of visible patches, exact area coverage",
       render_ctm_method},
      {"mpa", "modified painter's algorithm (seed ch. 5): clear, reflections back to front, add; --order", render_mpa},
      {"mzm", "modified z-buffer (seed ch. 6): nested frame/z-buffer pairs per mirror; --z, --spp", render_mzm},
      {"spa", "scan-plane algorithm (seed ch. 7): Y-buckets, lazy reflections, exact coverage, streamed rows",
       render_spa},
  };
  return methods;
}

const RenderMethod* find_render_method(const std::string& name) {
  for (const RenderMethod& m : render_methods())
    if (m.name == name) return &m;
  return nullptr;
}

}  // namespace catoptric
