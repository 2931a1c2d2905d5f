#include "raster/flatten.hpp"

#include <algorithm>
#include <cmath>

namespace catoptric::raster {

int flatten_steps(const forest::Bezier& b, double tolerance) {
  const auto& p = b.p;
  const double d1 = std::hypot(p[0].x - 2 * p[1].x + p[2].x, p[0].y - 2 * p[1].y + p[2].y);
  const double d2 = std::hypot(p[1].x - 2 * p[2].x + p[3].x, p[1].y - 2 * p[2].y + p[3].y);
  const double n = std::ceil(std::sqrt(0.75 * std::max(d1, d2) / tolerance));
  if (!(n >= 1)) return 1;  // NaN or 0: a straight piece
  return n > kMaxFlattenSteps ? kMaxFlattenSteps : int(n);
}

void flatten_cubic(const forest::Bezier& b, double tolerance, std::vector<forest::Point>& out) {
  const int n = flatten_steps(b, tolerance);
  for (int i = 1; i < n; ++i) out.push_back(forest::bezier_point(b, double(i) / n));
  out.push_back(b.p[3]);
}

void flatten_loop(const forest::Loop& loop, double tolerance, std::vector<forest::Point>& out) {
  if (loop.segments.empty()) return;
  out.push_back(loop.segments.front().p[0]);
  for (const forest::Bezier& b : loop.segments) flatten_cubic(b, tolerance, out);
  out.push_back(loop.segments.front().p[0]);  // closes a loop whose ends differ by rounding
}

}  // namespace catoptric::raster
