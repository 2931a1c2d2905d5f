#include "region/region_mask.hpp"

#include <algorithm>
#include <cmath>

#include "raster/coverage_raster.hpp"

namespace catoptric {

RegionMask::RegionMask(const Region& region, const Box2& box, double cell) : box_(box), cell_(cell) {
  nx_ = std::max(1, int(std::ceil((box.hi.x - box.lo.x) / cell)));
  ny_ = std::max(1, int(std::ceil((box.hi.y - box.lo.y) / cell)));
  std::vector<char> on(size_t(nx_) * ny_, 0);
  raster::CoverageAccumulator acc(nx_, ny_);
  for (const Polygon& loop : region.loops()) {
    std::vector<forest::Point> pts;
    pts.reserve(loop.size());
    // Cell coordinates, rows from the bottom of the box (orientation does not matter here).
    for (const Vec2& v : loop) pts.push_back({(v.x - box.lo.x) / cell, (v.y - box.lo.y) / cell});
    if (!pts.empty()) pts.push_back(pts.front());  // the accumulator takes closed polylines
    acc.polygon(pts);
  }
  acc.sweep([&](int r, int c, double) { on[size_t(r) * nx_ + c] = 1; });
  // Dilate by one cell (a polygon that only grazes a cell may leave no coverage there).
  std::vector<char> dil(on.size(), 0);
  for (int r = 0; r < ny_; ++r)
    for (int c = 0; c < nx_; ++c) {
      if (!on[size_t(r) * nx_ + c]) continue;
      for (int rr = std::max(0, r - 1); rr <= std::min(ny_ - 1, r + 1); ++rr)
        for (int cc = std::max(0, c - 1); cc <= std::min(nx_ - 1, c + 1); ++cc) dil[size_t(rr) * nx_ + cc] = 1;
    }
  sum_.assign(size_t(nx_ + 1) * (ny_ + 1), 0);
  for (int r = 0; r < ny_; ++r)
    for (int c = 0; c < nx_; ++c)
      sum_[size_t(r + 1) * (nx_ + 1) + c + 1] = dil[size_t(r) * nx_ + c] + sum_[size_t(r) * (nx_ + 1) + c + 1] +
                                                 sum_[size_t(r + 1) * (nx_ + 1) + c] - sum_[size_t(r) * (nx_ + 1) + c];
}

bool RegionMask::may_meet(double x0, double y0, double x1, double y1) const {
  // The region lies in the box: a box wholly outside it misses the region.
  if (x1 < box_.lo.x || x0 > box_.hi.x || y1 < box_.lo.y || y0 > box_.hi.y) return false;
  const int c0 = std::clamp(int(std::floor((x0 - box_.lo.x) / cell_)), 0, nx_ - 1);
  const int c1 = std::clamp(int(std::floor((x1 - box_.lo.x) / cell_)), 0, nx_ - 1);
  const int r0 = std::clamp(int(std::floor((y0 - box_.lo.y) / cell_)), 0, ny_ - 1);
  const int r1 = std::clamp(int(std::floor((y1 - box_.lo.y) / cell_)), 0, ny_ - 1);
  const auto at = [&](int r, int c) { return sum_[size_t(r) * (nx_ + 1) + c]; };
  return at(r1 + 1, c1 + 1) - at(r0, c1 + 1) - at(r1 + 1, c0) + at(r0, c0) > 0;
}

}  // namespace catoptric
