// Netpbm output, streamed band by band: P4 (PBM, black where luminance < 0.5), P5 (PGM,
// luminance) and P6 (PPM, RGB), 8 or 16 bits (16-bit samples big-endian, as netpbm wants).
// The kind comes from --pnm-kind, else from the output's extension (pbm, pgm, ppm; pnm and
// stdout give ppm).
#pragma once

#include "common/raster_driver.hpp"

namespace catoptric::drivers {

extern const RasterFormat kPnmFormat;

void draw_pnm(ForestSource& source, const DriverOptions& options, OutputFile& out);

}  // namespace catoptric::drivers
