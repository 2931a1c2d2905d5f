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

namespace {
// The closed segment [a, b] meets the closed box: Liang-Barsky clipping of the segment.
bool segment_meets_box(Vec2 a, Vec2 b, const BBox2& box) {
  double t0 = 0, t1 = 1;
  const Vec2 d = b - a;
  auto clip = [&](double p, double q) {  // p t <= q
    if (p == 0) return q >= 0;
    const double t = q / p;
    if (p < 0) {
      if (t > t1) return false;
      t0 = std::max(t0, t);
    } else {
      if (t < t0) return false;
      t1 = std::min(t1, t);
    }
    return true;
  };
  return clip(-d.x, a.x - box.x0) && clip(d.x, box.x1 - a.x) && clip(-d.y, a.y - box.y0) &&
         clip(d.y, box.y1 - a.y) && t0 <= t1;
}
}  // namespace

bool RegionLocator::meets_edges(const BBox2& box) const {
  if (strips_.empty()) return false;
  const double last = double(strips_.size() - 1);
  const auto first = size_t(std::clamp(std::floor((box.y0 - y0_) / strip_), 0.0, last));
  const auto end = size_t(std::clamp(std::floor((box.y1 - y0_) / strip_), 0.0, last));
  for (size_t k = first; k <= end; ++k)
    for (const Edge& e : strips_[k])
      if (segment_meets_box(e.a, e.b, box)) return true;
  return false;
}

}  // namespace catoptric
