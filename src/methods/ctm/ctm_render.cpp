#include "methods/ctm/ctm_render.hpp"

#include "methods/ctm/forest_convert.hpp"
#include "forest/memory_forest_source.hpp"
#include "raster/band_render.hpp"

namespace catoptric {

void render_ctm(const Scene& scene, const RenderRequest& req, const CtmOptions& options, RowSink& sink,
                CtmResult* stats) {
  CtmOptions opt = options;
  if (opt.pixel.x <= 0 || opt.pixel.y <= 0) fit_to_output(opt, scene, req.width, req.height);
  if (req.max_depth >= 0) opt.max_depth = req.max_depth;
  opt.progress = req.progress;
  CtmResult ctm = ctm_build(scene, opt);
  forest::MemoryForestSource source(ctm_to_forest(scene, ctm, opt.threads, ForestUse::kRaster));
  const forest::Forest& f = source.header();
  raster::RasterJob job;
  job.width = req.width;
  job.height = req.height;
  // The spec's pixel grid: [-w, w] x [-h, h] onto the whole raster, as rt and the other
  // methods sample it (a size of nearly the scene's aspect is stretched by under a pixel).
  job.map.scale = req.width / (2 * f.camera.half_width);
  job.map.y_stretch = (req.height / (2 * f.camera.half_height)) / job.map.scale;
  job.map.ox = req.width / 2.0;
  job.map.oy = req.height / 2.0;
  job.background = f.background;
  job.threads = req.threads;
  job.progress = req.progress;
  job.flat_estimates = req.flat_estimates;
  raster::render_bands(source, job, sink);
  if (stats) *stats = std::move(ctm);
}

}  // namespace catoptric
