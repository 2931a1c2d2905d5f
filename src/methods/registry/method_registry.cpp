// The one table of rendering methods. Adding a method is its own folder plus one row here:
// name, one-line summary, render function, the bench's knob, its own options, and what the
// thesis claims for it (docs/method-writers.md).
#include "methods/ctm/ctm_render.hpp"
#include "methods/method.hpp"
#include "methods/mpa/mpa.hpp"
#include "methods/mzm/mzm.hpp"
#include "methods/shared/region_method.hpp"
#include "methods/rt/rt_method.hpp"
#include "methods/spa/spa.hpp"

namespace catoptric {
namespace {

void render_ctm_method(const Scene& scene, const RenderRequest& req, RowSink& sink) {
  CtmOptions opt;
  opt.tol = req.tol;  // 0: render_ctm fits it to the size
  opt.measure_below_px = kRasterMeasureBelowPixels;
  opt.threads = req.threads;
  render_ctm(scene, req, opt, sink);
}

}  // namespace

const std::vector<RenderMethod>& render_methods() {
  using K = MethodKnob;
  static const std::vector<RenderMethod> methods = {
      {"rt",
       "reference mirror ray tracer (thesis 2.2.2), N x N stratified samples with --spp",
       render_raytrace,
       K::kSpp,
       {},
       {"ray tracing (2.2.2)", "O(n^d * R^2)", "O(n + d)"}},
      {"ctm",
       "curvilinear trapezoid method (thesis ch. 8): forest of visible patches, exact area "
       "coverage",
       render_ctm_method,
       K::kTol,
       {},
       {"curvilinear trapezoid method (ch. 8)", "O(d * n^(d+2))", "O(d * n^(d+2))"},
       true},
      {"mpa",
       "modified painter's algorithm (thesis ch. 5): clear, reflections back to front, add; "
       "--order",
       render_mpa,
       K::kTol,
       {kMpaOrder},
       {"modified painter's algorithm (ch. 5)", "O(n^d * n log n)", "O(n * d)"}},
      {"mzm",
       "modified z-buffer (thesis ch. 6): nested frame/z-buffer pairs per mirror; --z, --spp",
       render_mzm,
       K::kSpp,
       {kMzmZ, kMzmAa},
       {"modified z-buffer method (ch. 6)", "O(n^d)", "O(n + d + R^2)"}},
      {"spa",
       "scan-plane algorithm (thesis ch. 7): Y-buckets, lazy reflections, exact coverage, streamed "
       "rows",
       render_spa,
       K::kTol,
       {},
       {"scan-plane algorithm (ch. 7)", "O(n^d log n^d)", "O(n^d)"}},
  };
  return methods;
}

}  // namespace catoptric
