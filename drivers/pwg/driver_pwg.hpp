// PWG Raster (PWG 5102.4, the IPP Everywhere / CUPS driverless format), written directly:
// the sync word "RaS2", one 1796-byte big-endian page header, then the page's lines compressed
// with the PWG scheme (a line repeat byte, then PackBits-like runs of whole pixels). sRGB
// 8 or 16 bits per colour; values are the linear colours as they are (no gamma curve), like
// every raster driver here. Default 300 dpi. Streams band by band; each line is written once.
#pragma once

#include <string>

#include "driver.hpp"

namespace catoptric::drivers {

void draw_pwg(ForestSource& source, const DriverOptions& options, OutputFile& out);

// One line of pixels (bytes_per_pixel bytes each) in PWG's run encoding, without the line
// repeat byte (exposed for tests).
void pwg_encode_line(const unsigned char* line, int pixels, int bytes_per_pixel, std::string& out);

}  // namespace catoptric::drivers
