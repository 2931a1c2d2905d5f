#include "region/region_locator.hpp"

#include <algorithm>
#include <cmath>

namespace catoptric {

RegionLocator::RegionLocator(const Region& region, double strip) {
  if (!region.empty() && strip > 0) strips_ = LoopStrips(region.loops(), strip);
}

bool RegionLocator::contains(Vec2 p) const { return strips_.winding(p) > 0; }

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
  return strips_.any_edge(box.y0, box.y1, [&](const LoopStrips::Edge& e) { return segment_meets_box(e.a, e.b, box); });
}

}  // namespace catoptric
