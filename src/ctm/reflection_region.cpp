#include "ctm/reflection_region.hpp"

#include <cmath>
#include <functional>

#include "contour/contour_trace.hpp"
#include "contour/reflection_field.hpp"

namespace catoptric {

Polygon sphere_outline(const Camera& cam, const Sphere& s, double chord_tol) {
  const Vec3 v = s.center - cam.eye();
  const double pi = std::acos(-1.0);
  std::function<Vec2(double)> at;
  if (cam.projection() == Projection::kOrthographic) {
    const Vec2 c(dot(v, cam.right()), dot(v, cam.up()));
    at = [c, r = s.radius](double t) { return c + r * Vec2(std::cos(t), std::sin(t)); };
  } else {
    // Silhouette circle: the tangent cone from the eye touches the sphere at distance
    // L = sqrt(D^2 - r^2) from the eye, at angle alpha = asin(r / D) from the centre line.
    const double D = length(v);
    const Vec3 axis = v / D;
    const double sin_a = s.radius / D, cos_a = std::sqrt(1 - sin_a * sin_a);
    // The silhouette must lie in front of the eye's plane for the outline to be bounded.
    if (dot(axis, cam.forward()) <= sin_a * (1 + 1e-9)) return {};
    const Vec3 a = normalize(std::fabs(axis.x) < 0.9 ? cross(axis, Vec3(1, 0, 0)) : cross(axis, Vec3(0, 1, 0)));
    const Vec3 b = cross(axis, a);
    at = [&cam, axis, a, b, cos_a, sin_a, eye = cam.eye()](double t) {
      const Vec3 dir = cos_a * axis + sin_a * (std::cos(t) * a + std::sin(t) * b);
      return cam.project(eye + dir);
    };
  }
  // Adaptive bisection of the parameter until each chord's midpoint deviation is small.
  Polygon out;
  std::function<void(double, Vec2, double, Vec2, int)> refine = [&](double t0, Vec2 p0, double t1, Vec2 p1, int depth) {
    const double tm = 0.5 * (t0 + t1);
    const Vec2 pm = at(tm);
    if (depth < 20 && length(pm - 0.5 * (p0 + p1)) > chord_tol) {
      refine(t0, p0, tm, pm, depth + 1);
      refine(tm, pm, t1, p1, depth + 1);
    } else {
      out.push_back(p0);
    }
  };
  const int n0 = 16;
  for (int k = 0; k < n0; ++k) {
    const double t0 = 2 * pi * k / n0, t1 = 2 * pi * (k + 1) / n0;
    refine(t0, at(t0), t1, at(t1), 0);
  }
  return out;
}

namespace {

// Inserts projected midpoints between consecutive traced points until chords are within
// chord_tol; keeps each point's stage (the stage of the piece that starts there).
void densify(const ReflectionField& field, const TracedContour& traced, double chord_tol,
             std::vector<Vec2>& pts, std::vector<int>& stages) {
  const auto& src = traced.component.points;
  const size_t n = src.size();
  std::function<void(Vec2, Vec2, int, int)> refine = [&](Vec2 a, Vec2 b, int stage, int depth) {
    Vec2 m = 0.5 * (a + b);
    Vec2 q = m;
    if (depth < 12 && field.project_to_stage(stage, q, chord_tol * 1e-3) && length(q - m) > chord_tol &&
        length(q - m) < length(b - a)) {
      refine(a, q, stage, depth + 1);
      pts.push_back(q);
      stages.push_back(stage);
      refine(q, b, stage, depth + 1);
    }
  };
  for (size_t i = 0; i < n; ++i) {
    const int stage = i < traced.stages.size() ? traced.stages[i] : field.child_stage();
    pts.push_back(src[i]);
    stages.push_back(stage);
    refine(src[i], src[(i + 1) % n], stage, 0);
  }
}

}  // namespace

Region reflection_region(const Scene& scene, const Camera& camera, const std::vector<int>& string,
                         const BBox2& window, const Grid& grid, double tol, RegionStats* stats) {
  if (string.size() == 1) {
    const Polygon outline = sphere_outline(camera, scene.spheres[string[0]], tol / 4);
    if (!outline.empty()) return Region::from_loops(grid, {outline});
  }
  const Box2 box{{window.x0, window.y0}, {window.x1, window.y1}};
  const ReflectionField field(scene, string, box);
  ContourOptions opt;
  opt.eps = tol / 4;
  // The CTM prunes visible regions smaller than its output pixel (4 tol), so the search for
  // components need not resolve anything smaller either.
  opt.min_feature = 4 * tol;
  opt.fit_beziers = false;
  const ContourResult result = trace_contours(field, opt);
  if (stats) {
    stats->traced_components += result.contours.size();
    for (const std::string& d : result.diagnostics) stats->diagnostics.push_back(d);
  }
  const int child = field.child_stage();
  std::vector<Polygon> loops;
  for (const TracedContour& tc : result.contours) {
    std::vector<Vec2> pts;
    std::vector<int> stages;
    densify(field, tc, tol / 4, pts, stages);
    const size_t n = pts.size();
    if (string.size() > 1) {
      for (size_t i = 0; i < n; ++i) {
        const int before = stages[(i + n - 1) % n], after = stages[i];
        if (before == child || after == child) continue;
        // On the parent's outline or the window: push outwards along that stage's gradient.
        double v;
        Vec2 grad;
        if (field.stage(after, pts[i], v, grad) && length(grad) > 0) pts[i] += tol * normalize(grad);
      }
    }
    loops.push_back(std::move(pts));
  }
  return Region::from_loops(grid, loops);
}

}  // namespace catoptric
