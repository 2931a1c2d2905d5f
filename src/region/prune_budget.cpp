#include "region/prune_budget.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace catoptric {

PruneBudget::PruneBudget(double pixel, double budget) : pixel_(pixel), budget_(budget) {}

bool PruneBudget::try_leave_out(const BBox2& box, double area, double bound) {
  const double share = std::min(1.0, area / (pixel_ * pixel_));
  const double error = bound * share;
  const long x0 = long(std::floor(box.x0 / pixel_)), x1 = long(std::floor(box.x1 / pixel_));
  const long y0 = long(std::floor(box.y0 / pixel_)), y1 = long(std::floor(box.y1 / pixel_));
  // A box much wider than a pixel holds a long thin region: its share of each pixel is less
  // than its area, but the bound charges the whole area to each (conservative).
  if ((x1 - x0 + 1) * (y1 - y0 + 1) > 4096) return false;
  auto key = [](long x, long y) { return (uint64_t(uint32_t(x)) << 32) | uint32_t(y); };
  for (long x = x0; x <= x1; ++x)
    for (long y = y0; y <= y1; ++y) {
      const auto it = used_.find(key(x, y));
      if ((it == used_.end() ? 0.0 : it->second) + error > budget_) return false;
    }
  for (long x = x0; x <= x1; ++x)
    for (long y = y0; y <= y1; ++y) {
      double& u = used_[key(x, y)];
      u += error;
      most_ = std::max(most_, u);
    }
  return true;
}

}  // namespace catoptric
