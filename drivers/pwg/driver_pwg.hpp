// PWG Raster (PWG 5102.4, the IPP Everywhere / CUPS driverless format), written through
// libcups: cupsRasterInitPWGHeader fills the page header from the media (named by its size),
// cupsRasterWriteHeader2 writes it and cupsRasterWritePixels compresses the lines (a line
// repeat byte, then PackBits-like runs of whole pixels). sRGB 8 or 16 bits per colour; values
// are the linear colours as they are (no gamma curve), like every raster driver here. Default
// 300 dpi. Streams band by band; each line is written once.
#pragma once

#include "common/raster_driver.hpp"

namespace catoptric::drivers {

extern const RasterFormat kPwgFormat;

void draw_pwg(ForestSource& source, const DriverOptions& options, OutputFile& out);

}  // namespace catoptric::drivers
