// Exact area of a polygon inside an axis-aligned box, for references computed in the tests
// (pixel coverage of straight-edged shapes): Sutherland-Hodgman clipping against the box (exact
// for a convex clip window, whatever the polygon) and the shoelace formula. Any point type
// with members x and y and a constructor P{x, y}.
#pragma once

#include <cmath>
#include <vector>

namespace catoptric::test {

// Signed area of a closed polygon (positive when counter-clockwise).
template <class P>
double signed_area(const std::vector<P>& l) {
  double twice = 0;
  for (size_t i = 0; i < l.size(); ++i) {
    const P a = l[i], b = l[(i + 1) % l.size()];
    twice += a.x * b.y - a.y * b.x;
  }
  return twice / 2;
}

template <class P>
double area_in_box(const std::vector<P>& poly, double x0, double y0, double x1, double y1) {
  std::vector<P> cur(poly.begin(), poly.end()), next;
  auto clip = [&](auto inside, auto cross) {
    next.clear();
    for (size_t i = 0; i < cur.size(); ++i) {
      const P a = cur[i], b = cur[(i + 1) % cur.size()];
      if (inside(a)) next.push_back(a);
      if (inside(a) != inside(b)) next.push_back(cross(a, b));
    }
    cur.swap(next);
  };
  auto at_x = [](double x) {
    return [x](P a, P b) { return P{x, a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x)}; };
  };
  auto at_y = [](double y) {
    return [y](P a, P b) { return P{a.x + (b.x - a.x) * (y - a.y) / (b.y - a.y), y}; };
  };
  clip([&](P p) { return p.x >= x0; }, at_x(x0));
  clip([&](P p) { return p.x <= x1; }, at_x(x1));
  clip([&](P p) { return p.y >= y0; }, at_y(y0));
  clip([&](P p) { return p.y <= y1; }, at_y(y1));
  return std::abs(signed_area(cur));
}

}  // namespace catoptric::test
