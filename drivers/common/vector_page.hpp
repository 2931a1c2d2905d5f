// Where a vector driver puts the picture: the page size in device units and the map (scale +
// translation) from image-plane coordinates to it, uniform but for page_geometry.hpp's one
// exception (a --size device within a pixel of the picture's aspect is filled exactly).
// Shared by the pdf, pdf-haru, svg and hpgl drivers; the rules (--size, --page, --dpi,
// --margin, fit) are page_geometry.hpp's, re-expressed in the device's units.
#pragma once

#include "driver.hpp"

namespace catoptric::drivers {

struct VectorPage {
  double page_w = 0, page_h = 0;      // device units
  double scale = 1;                   // device units per image-plane unit (x)
  double scale_y = 1;                 // the same for y: equal to scale but for a --size device
                                      // of nearly the picture's aspect (page_geometry.hpp)
  double origin_x = 0, origin_y = 0;  // device position of the image-plane origin
  bool y_down = false;                // device y grows downwards (SVG)
  double pic_x0 = 0, pic_y0 = 0, pic_x1 = 0, pic_y1 = 0;  // picture rectangle, device units

  forest::Point map(forest::Point p) const {
    return {origin_x + scale * p.x, y_down ? origin_y - scale_y * p.y : origin_y + scale_y * p.y};
  }
};

// How a driver measures its page.
struct DeviceUnits {
  double per_inch;  // 72 for PDF points, 96 for SVG px, 1016 for HP-GL plotter units
  bool y_down;
  const char* default_page;  // page used when neither --size nor --page is given ("" = the
                             // forest's own raster size in px at default_dpi); a
                             // page_geometry.hpp name such as "297x210mm"
  double default_dpi;        // px per inch when sizes are given in pixels
};

// Resolves options against the forest with resolve_page (page_geometry.hpp). Pages are exact
// to 1/100 device unit (A4 in PDF is 595.28 x 841.89 pt). Throws InputError as resolve_page.
VectorPage vector_page(const forest::Forest& forest, const DriverOptions& options,
                       const DeviceUnits& units);

}  // namespace catoptric::drivers
