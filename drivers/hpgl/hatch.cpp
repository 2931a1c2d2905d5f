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
  // A cubic whose control points all lie on one side of the page is replaced by its control
  // polygon: the two paths differ only inside the control points' hull, so the winding number,
  // and every hatch line, on the page stays the same, and a curve far off the page costs three
  // edges instead of its flattening.
  auto off_page = [&](const forest::Bezier& m) {
    bool left = true, right = true, below = true, above = true;
    for (const forest::Point& q : m.p) {
      left = left && q.x < 0, right = right && q.x > page.page_w;
      below = below && q.y < 0, above = above && q.y > page.page_h;
    }
    return left || right || below || above;
  };
  for (const forest::Loop& loop : patch.boundary)
    for (const forest::Bezier& b : loop.segments) {
      forest::Bezier m, d;
      for (int k = 0; k < 4; ++k) m.p[k] = page.map(b.p[k]), d.p[k] = rot(m.p[k]);
      pts.clear();
      if (off_page(m))
        pts.assign(d.p + 1, d.p + 4);
      else
        raster::flatten_cubic(d, flatness, pts);
      forest::Point prev = d.p[0];
      for (const forest::Point& q : pts) {
        edges.push_back({prev, q});
        y_lo = std::min(y_lo, q.y), y_hi = std::max(y_hi, q.y);
        prev = q;
      }
    }
  if (edges.empty()) return;
  // Lines that lie wholly off the page would never be drawn, and hatch segments are clipped to
  // the page: a hostile forest with patches far off the page would otherwise cost time and
  // output without bound (structure-aware fuzzing found a 2.4 KB forest that took seconds).
  y_lo = std::max(y_lo, -c * page.page_w - spacing);
  y_hi = std::min(y_hi, c * page.page_h + spacing);
  // Lines on a global lattice so neighbouring patches' hatches line up.
  std::vector<double> ys;
  for (double y = std::ceil(y_lo / spacing) * spacing; y <= y_hi; y += spacing) ys.push_back(y);
  struct Crossing {
    double x;
    int winding;
  };
  // Each edge crosses the lines with min(a.y, b.y) <= y < max(a.y, b.y) (half-open: each vertex
  // counted once), found by bisection; crossings are collected per line in edge order.
  std::vector<std::vector<Crossing>> xs(ys.size());
  for (const Edge& e : edges) {
    const double lo = std::min(e.a.y, e.b.y), hi = std::max(e.a.y, e.b.y);
    const auto first = std::lower_bound(ys.begin(), ys.end(), lo);
    const auto last = std::lower_bound(first, ys.end(), hi);
    for (auto it = first; it != last; ++it) {
      const double t = (*it - e.a.y) / (e.b.y - e.a.y);
      xs[size_t(it - ys.begin())].push_back({e.a.x + t * (e.b.x - e.a.x), e.b.y > e.a.y ? 1 : -1});
    }
  }
  for (size_t k = 0; k < ys.size(); ++k) {
    std::vector<Crossing>& line = xs[k];
    // The page's part of this line: device x = c (x - y) in [0, w], y = c (x + y) in [0, h].
    const double y = ys[k];
    const double page_lo = std::max(y, -y);
    const double page_hi = std::min(y + page.page_w / c, page.page_h / c - y);
    std::sort(line.begin(), line.end(),
              [](const Crossing& a, const Crossing& b) { return a.x < b.x; });
    int w = 0;
    double start = 0;
    for (const Crossing& x : line) {
      const int before = w;
      w += x.winding;
      if (before == 0 && w != 0) start = x.x;
      if (before != 0 && w == 0 && x.x > start) {
        // Clipped to the page (a no-op for a picture on its page).
        const double a = std::max(start, page_lo), b = std::min(x.x, page_hi);
        if (a < b) out.push_back({unrot({a, y}), unrot({b, y})});
      }
    }
  }
}

}  // namespace catoptric::drivers
