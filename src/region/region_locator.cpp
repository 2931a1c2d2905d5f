#include "region/region_locator.hpp"

#include <algorithm>
#include <cmath>

namespace catoptric {

RegionLocator::RegionLocator(const Region& region, double strip) : strip_(strip) {
  if (region.empty() || !(strip > 0)) return;
  const BBox2 b = region.bbox();
  y0_ = b.y0;
  strips_.resize(size_t(std::max(1.0, std::ceil((b.y1 - b.y0) / strip_))) + 1);
  for (const Polygon& loop : region.loops())
    for (size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
      const Vec2 a = loop[j], c = loop[i];
      if (a.y == c.y) continue;  // a horizontal edge crosses no row
      const auto first = size_t(std::clamp(std::floor((std::min(a.y, c.y) - y0_) / strip_), 0.0,
                                           double(strips_.size() - 1)));
      const auto last = size_t(std::clamp(std::floor((std::max(a.y, c.y) - y0_) / strip_), 0.0,
                                          double(strips_.size() - 1)));
      for (size_t k = first; k <= last; ++k) strips_[k].push_back({a, c});
    }
}

bool RegionLocator::contains(Vec2 p) const {
  if (strips_.empty()) return false;
  const double k = std::floor((p.y - y0_) / strip_);
  if (k < 0 || k >= double(strips_.size())) return false;
  int w = 0;
  for (const Edge& e : strips_[size_t(k)]) w += winding_crossing(e.a, e.b, p);
  return w > 0;
}

}  // namespace catoptric
