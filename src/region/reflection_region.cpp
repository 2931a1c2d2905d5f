#include "region/reflection_region.hpp"

#include <cmath>
#include <functional>

#include "contour/contour_trace.hpp"
#include "contour/reflection_field.hpp"

namespace catoptric {

namespace {

// A closed curve at(t), t in [0, 2 pi), as a polygon: n0 equal pieces, each bisected in t
// (to max_depth) until every chord's midpoint is within chord_tol of the curve's.
Polygon sample_closed_curve(const std::function<Vec2(double)>& at, int n0, int max_depth, double chord_tol) {
  Polygon out;
  std::function<void(double, Vec2, double, Vec2, int)> refine = [&](double t0, Vec2 p0, double t1, Vec2 p1, int depth) {
    const double tm = 0.5 * (t0 + t1);
    const Vec2 pm = at(tm);
    if (depth < max_depth && length(pm - 0.5 * (p0 + p1)) > chord_tol) {
      refine(t0, p0, tm, pm, depth + 1);
      refine(tm, pm, t1, p1, depth + 1);
    } else {
      out.push_back(p0);
    }
  };
  const double pi = std::acos(-1.0);
  for (int k = 0; k < n0; ++k) {
    const double t0 = 2 * pi * k / n0, t1 = 2 * pi * (k + 1) / n0;
    refine(t0, at(t0), t1, at(t1), 0);
  }
  return out;
}

}  // namespace

Polygon sphere_outline(const Camera& cam, const Sphere& s, double chord_tol) {
  const Vec3 v = s.center - cam.eye();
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
  return sample_closed_curve(at, 16, 20, chord_tol);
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

// Level 0 when the sphere's projection is unbounded (it reaches behind the eye's plane, or
// around the eye: its outline is a hyperbola or parabola branch, or there is none). The eye
// rays that hit a sphere form a convex cone, so its trace on the image plane, clipped to the
// window, is convex: found from an interior point by bisecting the exit along rays, angles
// refined until each chord is within chord_tol of the boundary. Exact membership (the ray's
// distance to the centre), so nothing is traced. Perspective only (orthographic outlines are
// always bounded).
Polygon unbounded_outline(const Camera& cam, const Sphere& s, const BBox2& win, double chord_tol) {
  const Vec3 c = s.center - cam.eye();
  const double c2 = dot(c, c), r2 = s.radius * s.radius;
  auto inside = [&](Vec2 p) {
    if (p.x < win.x0 || p.x > win.x1 || p.y < win.y0 || p.y > win.y1) return false;
    if (c2 <= r2) return true;  // the eye inside the sphere: every ray hits it
    const Vec3 v = cam.forward() + p.x * cam.right() + p.y * cam.up();
    const double cv = dot(c, v);
    return cv > 0 && cv * cv >= (c2 - r2) * dot(v, v);
  };
  // An interior point: the centroid of the hits on a grid (convex set: the centroid is in it).
  const int nx = 256, ny = 256;
  Vec2 sum(0, 0);
  int hits = 0;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const Vec2 p{win.x0 + (win.x1 - win.x0) * (i + 0.5) / nx, win.y0 + (win.y1 - win.y0) * (j + 0.5) / ny};
      if (inside(p)) sum += p, ++hits;
    }
  if (hits == 0) return {};  // nothing, or smaller than a grid cell of the window
  const Vec2 o = sum / double(hits);
  if (!inside(o)) return {};
  const double reach = 2 * std::hypot(win.x1 - win.x0, win.y1 - win.y0);
  auto exit_at = [&](double t) {
    const Vec2 d{std::cos(t), std::sin(t)};
    double lo = 0, hi = reach;
    for (int k = 0; k < 60 && hi - lo > 1e-3 * chord_tol; ++k) {
      const double mid = 0.5 * (lo + hi);
      (inside(o + mid * d) ? lo : hi) = mid;
    }
    return o + lo * d;
  };
  // 64 pieces first, so that the window's corners are found before refining.
  return sample_closed_curve(exit_at, 64, 24, chord_tol);
}

bool in_loop(const Polygon& l, Vec2 p) {  // even-odd
  bool in = false;
  for (size_t i = 0, j = l.size() - 1; i < l.size(); j = i++)
    if ((l[i].y > p.y) != (l[j].y > p.y) && p.x < l[j].x + (p.y - l[j].y) * (l[i].x - l[j].x) / (l[i].y - l[j].y))
      in = !in;
  return in;
}

// The tracer resolves features down to its quadtree leaf: a ring thinner than that may come
// back as its outer loop alone, i.e. as the whole disc it encloses (a sphere behind the mirror
// on the eye-mirror axis: its reflection is a hairline annulus at the limb). So each traced
// loop whose box spans a few leaves is checked against the field on a 9 x 9 grid of its box:
// when most samples inside it that the loops' region (even-odd) covers and the parent's
// region holds are outside the child's, it is hollow there, and the loop goes (the ring it stands for is thinner than the
// leaf, below what the CTM models). Per loop, with box prefilters, so a trace that came back
// as thousands of tiny loops costs no more than it did.
void drop_hollow_loops(const ReflectionField& field, double leaf, std::vector<Polygon>& loops) {
  struct Box {
    double x0 = HUGE_VAL, y0 = HUGE_VAL, x1 = -HUGE_VAL, y1 = -HUGE_VAL;
    bool holds(Vec2 p) const { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
  };
  std::vector<Box> boxes(loops.size());
  for (size_t k = 0; k < loops.size(); ++k)
    for (const Vec2& v : loops[k])
      boxes[k] = {std::min(boxes[k].x0, v.x), std::min(boxes[k].y0, v.y), std::max(boxes[k].x1, v.x),
                  std::max(boxes[k].y1, v.y)};
  auto inside_loop = [&](size_t k, Vec2 p) { return boxes[k].holds(p) && in_loop(loops[k], p); };
  std::vector<bool> drop(loops.size(), false);
  for (size_t k = 0; k < loops.size(); ++k) {
    const Box& b = boxes[k];
    if (b.x1 - b.x0 < 2 * leaf || b.y1 - b.y0 < 2 * leaf) continue;
    int inside = 0, wrong = 0;
    for (int i = 0; i < 9; ++i)
      for (int j = 0; j < 9; ++j) {
        const Vec2 p{b.x0 + (b.x1 - b.x0) * (i + 0.5) / 9, b.y0 + (b.y1 - b.y0) * (j + 0.5) / 9};
        if (!inside_loop(k, p)) continue;
        bool covered = false;  // by the loops' region, even-odd
        for (size_t m = 0; m < loops.size(); ++m)
          if (inside_loop(m, p)) covered = !covered;
        if (!covered) continue;
        // Only the child's own stage is evidence: outside a parent stage lies the band the
        // loop was pushed out by on purpose (the parent's clip takes it off).
        const int failing = field.first_failing(p);
        if (failing >= 0 && failing != field.child_stage()) continue;
        ++inside;
        if (failing >= 0) ++wrong;
      }
    drop[k] = inside >= 8 && 2 * wrong > inside;
  }
  size_t w = 0;
  for (size_t k = 0; k < loops.size(); ++k)
    if (!drop[k]) {
      if (w != k) loops[w] = std::move(loops[k]);  // (a self-move would empty it)
      ++w;
    }
  loops.resize(w);
}

}  // namespace

Region reflection_region(const Scene& scene, const Camera& camera, const std::vector<int>& string,
                         const BBox2& window, const Grid& grid, double tol, RegionStats* stats) {
  if (string.size() == 1) {
    const Sphere& s = scene.spheres[string[0]];
    const Polygon outline = sphere_outline(camera, s, tol / 4);
    if (!outline.empty()) return Region::from_loops(grid, {outline});
    if (camera.projection() == Projection::kPerspective) {
      const Polygon clipped = unbounded_outline(camera, s, window, tol / 4);
      return clipped.empty() ? Region(grid) : Region::from_loops(grid, {clipped});
    }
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
  drop_hollow_loops(field, opt.min_feature, loops);
  return Region::from_loops(grid, loops);
}

}  // namespace catoptric
