// The raster drivers' reference, computed without the rasteriser they call: a forest of
// straight-edged convex patches (so no curve is flattened and coverage is exactly the polygons'
// area), and its picture by exact polygon-in-pixel areas (tests/exact_area.hpp) composited as
// the forest format defines a subdivision: background * (1 - covered) + sum of cover * colour.
#pragma once

#include <algorithm>
#include <vector>

#include "exact_area.hpp"
#include "fixtures/forest_fixtures.hpp"

namespace catoptric::test {

struct FlatPolygon {
  std::vector<forest::Point> points;  // convex, counter-clockwise
  forest::Colour colour;
};

// In a 640 x 480 picture (w = 1, h = 0.75): a rectangle, a triangle, a quadrilateral cut along
// its diagonal into two patches that share the edge (one with a colour outside [0, 1], which
// drivers clamp), and a sliver thinner than a pixel.
inline std::vector<FlatPolygon> reference_polygons() {
  return {
      {{{-0.9, -0.6}, {-0.3, -0.6}, {-0.3, 0.1}, {-0.9, 0.1}}, {0.8, 0.2, 0.1}},
      {{{-0.2, -0.5}, {0.5, -0.6}, {0.1, 0.55}}, {0.1, 0.3, 0.7}},
      {{{0.55, 0.1}, {0.95, 0.2}, {0.9, 0.7}}, {0.2, 0.6, 0.2}},
      {{{0.55, 0.1}, {0.9, 0.7}, {0.5, 0.6}}, {1.2, 0.9, -0.1}},
      {{{-0.95, 0.3}, {-0.35, 0.32}, {-0.35, 0.325}}, {0.9, 0.9, 0.3}},
  };
}

// y range of a convex polygon on the vertical line at x (which it must meet).
inline void convex_span(const std::vector<forest::Point>& p, double x, double& lo, double& hi) {
  lo = 1e300, hi = -1e300;
  auto take = [&](double y) { lo = std::min(lo, y), hi = std::max(hi, y); };
  for (size_t i = 0; i < p.size(); ++i) {
    const forest::Point a = p[i], b = p[(i + 1) % p.size()];
    if (a.x == b.x) {
      if (a.x == x) take(a.y), take(b.y);
    } else if (std::min(a.x, b.x) <= x && x <= std::max(a.x, b.x)) {
      take(a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x));
    }
  }
}

// A patch of a convex polygon: its loop, and one trapezoid per slab between vertex abscissae.
inline forest::Patch polygon_patch(const FlatPolygon& poly, uint32_t node) {
  forest::Patch patch;
  patch.node = node;
  forest::Loop loop;
  const auto& p = poly.points;
  for (size_t i = 0; i < p.size(); ++i)
    loop.segments.push_back(fixtures::line_segment(p[i], p[(i + 1) % p.size()]));
  patch.boundary.push_back(loop);
  std::vector<double> xs;
  for (const forest::Point& q : p) xs.push_back(q.x);
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  for (size_t k = 0; k + 1 < xs.size(); ++k) {
    double lo0, hi0, lo1, hi1;
    convex_span(p, xs[k], lo0, hi0);
    convex_span(p, xs[k + 1], lo1, hi1);
    forest::Trapezoid t;
    t.x0 = xs[k], t.x1 = xs[k + 1];
    t.bottom = {fixtures::line_segment({t.x0, lo0}, {t.x1, lo1})};
    t.top = {fixtures::line_segment({t.x0, hi0}, {t.x1, hi1})};
    patch.trapezoids.push_back(t);
  }
  patch.colour.constant = poly.colour;
  fixtures::update_bounds(patch);
  return patch;
}

inline forest::Forest polygon_forest() {
  forest::Forest f;
  f.camera.projection = forest::Projection::kOrthographic;
  f.camera.half_width = 1.0, f.camera.half_height = 0.75;
  f.image_width = 640, f.image_height = 480;
  f.tolerance = 1e-9;  // a fine file grid: coordinates read back within 2.5e-10
  f.max_depth = 0;
  f.background = {0.05, 0.05, 0.1};
  const auto polys = reference_polygons();
  for (uint32_t i = 0; i < polys.size(); ++i) {
    f.sphere_names.push_back(std::string(1, char('A' + i)));
    f.nodes.push_back({-1, 0, {i}, polys[i].colour});
    f.additive.push_back(polygon_patch(polys[i], i));
    f.subdivision.push_back(polygon_patch(polys[i], i));
  }
  return f;
}

// The exact linear picture at w x h under the device map px = ox + scale x, py = oy - scale y.
inline std::vector<double> exact_polygon_picture(int w, int h, double scale, double ox, double oy) {
  const auto polys = reference_polygons();
  const forest::Colour bg = polygon_forest().background;
  std::vector<double> img(size_t(w) * h * 3);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const double x0 = (i - ox) / scale, x1 = (i + 1 - ox) / scale;
      const double y0 = (oy - j - 1) / scale, y1 = (oy - j) / scale;
      double covered = 0, rgb[3] = {0, 0, 0};
      for (const FlatPolygon& poly : polys) {
        double px0 = 1e300, px1 = -1e300, py0 = 1e300, py1 = -1e300;
        for (const forest::Point& q : poly.points)
          px0 = std::min(px0, q.x), px1 = std::max(px1, q.x), py0 = std::min(py0, q.y),
          py1 = std::max(py1, q.y);
        if (px1 < x0 || px0 > x1 || py1 < y0 || py0 > y1) continue;  // boxes apart
        const double c = area_in_box(poly.points, x0, y0, x1, y1) * scale * scale;
        covered += c;
        rgb[0] += c * poly.colour.r, rgb[1] += c * poly.colour.g, rgb[2] += c * poly.colour.b;
      }
      double* px = &img[(size_t(j) * w + i) * 3];
      px[0] = bg.r * (1 - covered) + rgb[0];
      px[1] = bg.g * (1 - covered) + rgb[1];
      px[2] = bg.b * (1 - covered) + rgb[2];
    }
  return img;
}

}  // namespace catoptric::test
