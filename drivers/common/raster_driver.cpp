#include "common/raster_driver.hpp"

#include "raster/band_render.hpp"
#include "core/error.hpp"

namespace catoptric::drivers {

void render_page(ForestSource& source, const DriverOptions& options, const PageGeometry& page,
                 const std::function<void(int, int, const double*)>& rows) {
  raster::RasterJob job;
  job.width = page.width_px, job.height = page.height_px;
  job.map = page.map;
  job.background = source.header().background;
  job.threads = options.threads;
  job.progress = options.progress;
  raster::render_bands(source, job, rows);
}

void check_bit_depth(const DriverOptions& options, const char* driver, bool allow_one) {
  if (options.bit_depth == 8 || options.bit_depth == 16 || (allow_one && options.bit_depth == 1))
    return;
  throw InputError(std::string("--bit-depth: the ") + driver + " driver writes " +
                   (allow_one ? "1 (pbm), 8 or 16" : "8 or 16") + " bits, got " +
                   std::to_string(options.bit_depth));
}

}  // namespace catoptric::drivers
