#include "hpgl/hatch.hpp"

#include <algorithm>
#include <cmath>

#include "raster/flatten.hpp"
#include "common/coons_pieces.hpp"

namespace catoptric::drivers {

double hatch_spacing(const forest::Colour& c, double dense) {
  auto cl = [](double v) { return v > 0 ? (v < 1 ? v : 1) : 0; };
  const double grey = 0.299 * cl(c.r) + 0.587 * cl(c.g) + 0.114 * cl(c.b);
  if (grey > 0.8) return 0;
  return dense * (1 + 5 * grey);
}

void hatch_patch(const forest::Patch& patch, const VectorPage& page, double spacing,
                 double flatness, std::vector<HatchLine>& out) {
  if (!(spacing > 0)) return;
  // Work in coordinates rotated by -45 degrees, where hatch lines are horizontal.
  const double c = std::sqrt(0.5);
  auto rot = [&](forest::Point p) { return forest::Point{c * (p.x + p.y), c * (p.y - p.x)}; };
  auto unrot = [&](forest::Point p) { return forest::Point{c * (p.x - p.y), c * (p.x + p.y)}; };
  struct Edge {
    forest::Point a, b;
  };
  std::vector<Edge> edges;
  double y_lo = 1e300, y_hi = -1e300;
  std::vector<forest::Point> pts;
  for (const forest::Loop& loop : patch.boundary)
    for (const forest::Bezier& b : loop.segments) {
      forest::Bezier d;
      for (int k = 0; k < 4; ++k) d.p[k] = rot(page.map(b.p[k]));
      pts.clear();
      raster::flatten_cubic(d, flatness, pts);
      forest::Point prev = d.p[0];
      for (const forest::Point& q : pts) {
        edges.push_back({prev, q});
        y_lo = std::min(y_lo, q.y), y_hi = std::max(y_hi, q.y);
        prev = q;
      }
    }
  if (edges.empty()) return;
  struct Crossing {
    double x;
    int winding;
  };
  std::vector<Crossing> xs;
  // Lines on a global lattice so neighbouring patches' hatches line up.
  for (double y = std::ceil(y_lo / spacing) * spacing; y <= y_hi; y += spacing) {
    xs.clear();
    for (const Edge& e : edges) {
      if ((e.a.y <= y) == (e.b.y <= y)) continue;  // half-open rule: each vertex counted once
      const double t = (y - e.a.y) / (e.b.y - e.a.y);
      xs.push_back({e.a.x + t * (e.b.x - e.a.x), e.b.y > e.a.y ? 1 : -1});
    }
    std::sort(xs.begin(), xs.end(), [](const Crossing& a, const Crossing& b) { return a.x < b.x; });
    int w = 0;
    double start = 0;
    for (const Crossing& x : xs) {
      const int before = w;
      w += x.winding;
      if (before == 0 && w != 0) start = x.x;
      if (before != 0 && w == 0 && x.x > start) out.push_back({unrot({start, y}), unrot({x.x, y})});
    }
  }
}

}  // namespace catoptric::drivers
