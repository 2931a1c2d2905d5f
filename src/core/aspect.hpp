// Whether a raster of width_px x height_px keeps a picture's aspect (width / height): the width
// the height implies is within one pixel of the one asked for. One rule for the CLI, which
// refuses other sizes, and for the drivers, which fill such a device exactly
// (drivers/common/page_geometry.hpp).
#pragma once

#include <cmath>

namespace catoptric {

inline double width_for_aspect(double height_px, double aspect) { return height_px * aspect; }

inline bool keeps_aspect(double width_px, double height_px, double aspect) {
  return std::abs(width_px - width_for_aspect(height_px, aspect)) <= 1.0;
}

}  // namespace catoptric
