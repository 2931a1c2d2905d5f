// Where the picture lands on a device: the raster or page size and the uniform map from
// image-plane coordinates to device pixels. Shared by every driver.
//
//   --size WxH           a W x H pixel device;
//   --page P [--dpi N]   a page (a3, a4, a5, letter, legal, or "210x297mm", "8.5x11in",
//                        "21x29.7cm") rasterised at N dpi (the driver's default when 0);
//   neither              the forest's own image_width x image_height raster, whose pixel grid
//                        is exactly the scene spec's (pixel (i, j) centred at device i+0.5, j+0.5).
// --margin MM keeps a blank border. With fit (the default) the picture is scaled uniformly to
// the largest size inside the margins and centred; without fit it keeps its native size (the
// forest's raster, 1 px per device pixel) and is centred. The map does not distort (one scale),
// except that a --size device within one pixel of the picture's aspect is filled exactly, as the
// spec's pixel grid fills it: x and y scales then differ by under a pixel over the picture.
#pragma once

#include <string>

#include "driver.hpp"
#include "raster/coverage_raster.hpp"

namespace catoptric::drivers {

struct PageGeometry {
  int width_px = 0, height_px = 0;  // device raster
  double dpi = 0;                   // device resolution (for page sizes in print headers)
  raster::DeviceMap map;                    // image plane -> device pixels
  // The picture's box [-w, w] x [-h, h] in device pixels.
  double pic_x0 = 0, pic_y0 = 0, pic_x1 = 0, pic_y1 = 0;
  double width_in() const { return width_px / dpi; }
  double height_in() const { return height_px / dpi; }
};

// Page name or custom size to inches; throws InputError("--page: ...").
void parse_page_size(const std::string& page, double& width_in, double& height_in);

// --dpi, or default_dpi when it is 0; throws InputError("--dpi: ...") outside (0, 1e5].
double resolve_dpi(const DriverOptions& options, double default_dpi);

// Resolves the options against the forest's frame. default_dpi is used when options.dpi is 0.
// Throws InputError for impossible requests (margins eating the page, absurd sizes).
PageGeometry resolve_page(const forest::Forest& header, const DriverOptions& options,
                          double default_dpi);

// Largest device dimension accepted (pixels per side).
inline constexpr int kMaxDevicePixels = 1 << 20;

}  // namespace catoptric::drivers
