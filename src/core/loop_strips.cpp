#include "core/loop_strips.hpp"

#include <algorithm>
#include <cmath>

namespace catoptric {

LoopStrips::LoopStrips(const std::vector<std::vector<Vec2>>& loops, double strip, size_t max_strips)
    : strip_(strip) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& loop : loops)
    for (const Vec2& v : loop) lo = std::min(lo, v.y), hi = std::max(hi, v.y);
  if (!(lo <= hi) || !(strip > 0)) return;
  y0_ = lo;
  const double needed = std::ceil((hi - lo) / strip_);
  if (needed + 1 > double(max_strips))
    strip_ = (hi - lo) / double(std::max<size_t>(max_strips, 2) - 1);
  strips_.resize(size_t(std::max(1.0, std::ceil((hi - lo) / strip_))) + 1);
  for (const auto& loop : loops)
    for (size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
      const Vec2 a = loop[j], b = loop[i];
      for (size_t k = strip_of(std::min(a.y, b.y)), last = strip_of(std::max(a.y, b.y)); k <= last;
           ++k)
        strips_[k].push_back({a, b});
    }
}

size_t LoopStrips::strip_of(double y) const {
  const double k = std::floor((y - y0_) / strip_);
  return size_t(std::clamp(k, 0.0, double(strips_.size() - 1)));
}

int LoopStrips::winding(Vec2 p) const {
  if (strips_.empty()) return 0;
  // Only an edge whose y-range holds p.y can cross p's row (winding_crossing's rule), and it is
  // listed in p's strip. Clamping keeps a point beyond the strips with the nearest, whose
  // edges then cross nothing at its row.
  int w = 0;
  for (const Edge& e : strips_[strip_of(p.y)]) w += winding_crossing(e.a, e.b, p);
  return w;
}

}  // namespace catoptric
