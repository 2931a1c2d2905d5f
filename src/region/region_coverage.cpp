#include "region/region_coverage.hpp"

#include <algorithm>
#include <cmath>

#include "raster/coverage_raster.hpp"

namespace catoptric {

PixelBox region_pixel_box(const Region& region, const PixelGrid& grid) {
  PixelBox box;
  if (region.empty()) return box;
  const BBox2 b = region.bbox();
  box.x0 = std::max(0, int(std::floor(grid.col_of(b.x0))));
  box.x1 = std::min(grid.width, int(std::floor(grid.col_of(b.x1))) + 1);
  box.y0 = std::max(0, int(std::floor(grid.row_of(b.y1))));
  box.y1 = std::min(grid.height, int(std::floor(grid.row_of(b.y0))) + 1);
  if (box.empty()) box = PixelBox{};
  return box;
}

void region_coverage(const Region& region, const PixelGrid& grid, const PixelBox& box,
                     std::vector<float>& cov) {
  cov.assign(box.size(), 0.0f);
  if (box.empty()) return;
  raster::CoverageAccumulator acc(box.width(), box.height());
  std::vector<forest::Point> pts;
  for (const Polygon& loop : region.loops()) {
    pts.clear();
    for (const Vec2& p : loop) pts.push_back({grid.col_of(p.x) - box.x0, grid.row_of(p.y) - box.y0});
    if (pts.empty()) continue;
    pts.push_back(pts.front());  // polygon() takes a closed polyline
    acc.polygon(pts);
  }
  const int w = box.width();
  acc.sweep([&](int r, int c, double a) { cov[size_t(r) * w + c] = float(a); });
}

}  // namespace catoptric
