// Exact area coverage of a Region over a window of output pixels: the drivers' shared
// area-coverage rasteriser (src/raster/coverage_raster.hpp) applied to the CTM's polygon
// regions. Used by the raster methods (mpa, mzm, spa) for their anti-aliased edges.
#pragma once

#include <vector>

#include "region/region.hpp"
#include "scene/camera.hpp"

namespace catoptric {

// A half-open rectangle of pixels [x0, x1) x [y0, y1), rows counted from the top.
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  size_t size() const { return empty() ? 0 : size_t(width()) * height(); }
};

// The pixels in both boxes (an empty box when they do not meet).
inline PixelBox intersect(const PixelBox& a, const PixelBox& b) {
  PixelBox r{a.x0 > b.x0 ? a.x0 : b.x0, a.y0 > b.y0 ? a.y0 : b.y0, a.x1 < b.x1 ? a.x1 : b.x1,
             a.y1 < b.y1 ? a.y1 : b.y1};
  return r.empty() ? PixelBox{} : r;
}

// The pixels the region's bounding box touches, clipped to the image.
PixelBox region_pixel_box(const Region& region, const PixelGrid& grid);

// cov[(j - box.y0) * box.width() + (i - box.x0)] = area of pixel (i, j) inside the region, as a
// fraction of the pixel, exact for the polygon (the region's loops are already within the
// method's tolerance of the true curves). `cov` is resized to box.size().
void region_coverage(const Region& region, const PixelGrid& grid, const PixelBox& box,
                     std::vector<float>& cov);

}  // namespace catoptric
