#include "region/prune_budget.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace catoptric {

PruneBudget::PruneBudget(Vec2 pixel, Vec2 origin, double budget)
    : pixel_(pixel), origin_(origin), budget_(budget) {}

bool PruneBudget::try_leave_out(const BBox2& b, double area, double bound) {
  // In pixel units from the grid's corner.
  const BBox2 box{(b.x0 - origin_.x) / pixel_.x, (b.y0 - origin_.y) / pixel_.y, (b.x1 - origin_.x) / pixel_.x,
                  (b.y1 - origin_.y) / pixel_.y};
  area /= pixel_.x * pixel_.y;
  const long x0 = long(std::floor(box.x0)), x1 = long(std::floor(box.x1));
  const long y0 = long(std::floor(box.y0)), y1 = long(std::floor(box.y1));
  if ((x1 - x0 + 1) * (y1 - y0 + 1) > 4096) return false;
  auto key = [](long x, long y) { return (uint64_t(uint32_t(x)) << 32) | uint32_t(y); };
  // The region covers at most min(area, area of its box in the pixel) of each pixel.
  auto share = [&](long x, long y) {
    const double wx = std::min(box.x1, double(x + 1)) - std::max(box.x0, double(x));
    const double wy = std::min(box.y1, double(y + 1)) - std::max(box.y0, double(y));
    return std::min(area, std::max(0.0, wx) * std::max(0.0, wy));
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
