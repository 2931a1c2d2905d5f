// PNG output: exact area-coverage anti-aliasing, RGB 8 or 16 bit, streamed band by band
// through libpng (rows written as they are finished, so memory does not grow with height).
// The resolution goes into a pHYs chunk (default 96 dpi).
#pragma once

#include "common/raster_driver.hpp"

namespace catoptric::drivers {

extern const RasterFormat kPngFormat;

void draw_png(ForestSource& source, const DriverOptions& options, OutputFile& out);

}  // namespace catoptric::drivers
