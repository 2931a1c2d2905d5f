#include "region/prune_budget.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace catoptric {

PruneBudget::PruneBudget(double pixel, double budget) : pixel_(pixel), budget_(budget) {}

bool PruneBudget::try_leave_out(const BBox2& box, double area, double bound) {
  const long x0 = long(std::floor(box.x0 / pixel_)), x1 = long(std::floor(box.x1 / pixel_));
  const long y0 = long(std::floor(box.y0 / pixel_)), y1 = long(std::floor(box.y1 / pixel_));
  if ((x1 - x0 + 1) * (y1 - y0 + 1) > 4096) return false;
  auto key = [](long x, long y) { return (uint64_t(uint32_t(x)) << 32) | uint32_t(y); };
  // The region covers at most min(area, area of its box in the pixel) of each pixel.
  auto share = [&](long x, long y) {
    const double wx = std::min(box.x1, (x + 1) * pixel_) - std::max(box.x0, x * pixel_);
    const double wy = std::min(box.y1, (y + 1) * pixel_) - std::max(box.y0, y * pixel_);
    return std::min(area, std::max(0.0, wx) * std::max(0.0, wy)) / (pixel_ * pixel_);
  };
  for (long x = x0; x <= x1; ++x)
    for (long y = y0; y <= y1; ++y) {
      const auto it = used_.find(key(x, y));
      if ((it == used_.end() ? 0.0 : it->second) + bound * share(x, y) > budget_) return false;
    }
  for (long x = x0; x <= x1; ++x)
    for (long y = y0; y <= y1; ++y) {
      double& u = used_[key(x, y)];
      u += bound * share(x, y);
      most_ = std::max(most_, u);
    }
  return true;
}

}  // namespace catoptric
