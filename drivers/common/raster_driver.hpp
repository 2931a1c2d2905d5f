// What the raster drivers (png, pnm, pwg) share: page geometry, banded rendering of the
// subdivision view, and quantisation. Values are linear and clamped, with no gamma curve
// (the scene spec); grey is the Rec. 709 luminance of the linear values.
#pragma once

#include "io/raster_writer.hpp"

#include <functional>

#include "driver.hpp"
#include "common/page_geometry.hpp"

namespace catoptric::drivers {

// One quantiser for every raster output (src/io/raster_writer.hpp): clamp, round, no gamma.
inline unsigned quantise_channel(double v, unsigned maxval) { return quantise(v, maxval); }

inline double luminance(const double* rgb) {
  return 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
}

// Renders the page band by band; `rows(first_row, count, rgb)` gets linear RGB rows in order.
void render_page(ForestSource& source, const DriverOptions& options, const PageGeometry& page,
                 const std::function<void(int first_row, int count, const double* rgb)>& rows);

// Checks --bit-depth against what a driver supports ("8 16" or "1 8 16").
void check_bit_depth(const DriverOptions& options, const char* driver, bool allow_one = false);

}  // namespace catoptric::drivers
