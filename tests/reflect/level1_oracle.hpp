// The reference for level-1 contours, independent of src/reflect: membership of R(SO) from
// the independent tracer of tests/oracle/ (its own camera, intersection and reflection) on a
// scene holding only O and S: the eye ray meets O and its mirror ray meets S next. Where S is
// the eye ray's first hit (S hides O there, but R(SO) ignores that occlusion) the forced chain
// decides instead (tests/contour/contour_oracle.hpp); `forced_samples()` counts how often.
// Boundary points by bisection along lines.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "contour/contour_oracle.hpp"
#include "core/bezier.hpp"
#include "scene/scene.hpp"

namespace catoptric::test {

// A scene with mirror O (index 0) and reflected sphere S (index 1), camera and image as in
// `base`. O gets reflectance 0.5, S none, max_depth 1.
inline Scene two_sphere_scene(const Scene& base, const Sphere& mirror, const Sphere& reflected) {
  Scene s = base;
  s.max_depth = 1;
  s.spheres = {mirror, reflected};
  s.spheres[0].name = "O";
  s.spheres[0].reflectance = 0.5;
  s.spheres[1].name = "S";
  s.spheres[1].reflectance = 0.0;
  return s;
}

class Level1Oracle {
 public:
  explicit Level1Oracle(const Scene& two_spheres)
      : scene_(two_spheres), oracle_(oracle_for(two_spheres)) {}
  const Scene& scene() const { return scene_; }

  // 1: in R(SO); 0: not.
  int classify(Vec2 p) const {
    const oracle::ORay eye = oracle_.eye_ray(p.x, p.y);
    const oracle::OSphere& o = oracle_.scene().spheres[0];
    if (oracle::front_hit(eye, o.center, o.radius) == oracle::kMiss) return 0;  // off O's image
    double t;
    if (oracle_.nearest(eye, -1, t) == 1) {
      ++forced_;
      return forced_inside(oracle_, {1, 0}, p) ? 1 : 0;
    }
    // O is the first hit: its mirror ray must meet S.
    const oracle::V3 hit = eye.origin + t * eye.dir;
    const oracle::V3 n = (hit - o.center) / o.radius;
    const oracle::ORay m{hit, glm::normalize(oracle::mirror(eye.dir, n))};
    return oracle_.nearest(m, 0, t) == 1 ? 1 : 0;
  }
  long forced_samples() const { return forced_; }

  // Boundary point between a and b (different classes) by bisection to the last bit.
  bool bisect(Vec2 a, Vec2 b, Vec2& out) const {
    const int ca = classify(a);
    if (ca == classify(b)) return false;
    for (int i = 0; i < 200; ++i) {
      const Vec2 m = 0.5 * (a + b);
      if (m == a || m == b) break;
      (classify(m) == ca ? a : b) = m;
    }
    out = 0.5 * (a + b);
    return true;
  }

  // Distance from p to the nearest boundary point: the nearest first crossing over 64
  // directions (within a factor 1/cos(pi/64) = 1.0012 of the true distance, and never
  // below it); -1 when no direction crosses within reach.
  double distance_to_boundary(Vec2 p, double reach) const {
    double best = -1;
    for (int k = 0; k < 64; ++k) {
      const double a = M_PI * k / 32;
      const double d = distance_along(p, Vec2(std::cos(a), std::sin(a)), reach, true);
      if (d >= 0 && (best < 0 || d < best)) best = d;
    }
    return best;
  }

  // Distance from p to the boundary crossing of the line p + s n nearest to p, |s| <= reach
  // (expanding bracket from 1e-13 reach, so that thin slivers such as a crescent's tips are
  // not stepped over, then bisection); -1 when none is found.
  // With `one_sided` only s >= 0 is searched.
  double distance_along(Vec2 p, Vec2 n, double reach, bool one_sided = false) const {
    const int c0 = classify(p);
    for (double h = reach * 1e-13; h <= reach; h *= 2) {
      for (double sgn : {1.0, -1.0}) {
        if (one_sided && sgn < 0) continue;
        const Vec2 q = p + sgn * h * n;
        if (classify(q) != c0) {
          Vec2 x(0.0);
          bisect(p, q, x);
          return length(x - p);
        }
      }
    }
    return -1;
  }

 private:
  Scene scene_;
  Tracer oracle_;
  mutable long forced_ = 0;
};

struct OracleError {
  double max = 0;   // largest distance to the oracle's boundary
  int checked = 0;  // points measured
  int skipped = 0;  // points with no boundary crossing within reach along the normal
};

// Contour points against the oracle, along the normals of the closed polyline (at a cusp,
// where the normal is undefined, the distance to the boundary itself).
inline OracleError point_error(const Level1Oracle& oracle, const std::vector<Vec2>& pts,
                               double reach) {
  OracleError e;
  const size_t n = pts.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2 t = pts[(i + 1) % n] - pts[(i + n - 1) % n];
    double d =
        length(t) > 0 ? oracle.distance_along(pts[i], Vec2(-t.y, t.x) / length(t), reach) : -1.0;
    if (d < 0) d = oracle.distance_to_boundary(pts[i], reach);
    if (d < 0) {
      ++e.skipped;
      continue;
    }
    ++e.checked;
    e.max = std::max(e.max, d);
  }
  return e;
}

// `samples` points per cubic against the oracle: the distance along the cubic's normal (an
// upper bound of the distance to the boundary), and where that exceeds `exact_above` the
// distance to the boundary itself (Level1Oracle::distance_to_boundary): near a cusp the
// normal line can meet the boundary much farther away than its nearest point.
inline OracleError chain_error(const Level1Oracle& oracle, const CubicChain& chain, int samples,
                               double reach, double exact_above = INFINITY) {
  OracleError e;
  for (const Cubic& c : chain) {
    for (int i = 0; i < samples; ++i) {
      const double t = (i + 0.5) / samples;
      const Vec2 d = c.derivative(t);
      if (length(d) == 0) continue;
      double dist = oracle.distance_along(c.eval(t), Vec2(-d.y, d.x) / length(d), reach);
      if (dist < 0 || dist > exact_above) dist = oracle.distance_to_boundary(c.eval(t), reach);
      if (dist < 0) {
        ++e.skipped;
        continue;
      }
      ++e.checked;
      e.max = std::max(e.max, dist);
    }
  }
  return e;
}

// The other direction: the largest distance from a point of the true contour (`pts`) to the
// chain (sampled at `samples` points per cubic, as a polyline). A chain within eps of the
// curve at every one of its samples can still miss a stretch of the curve; this catches that.
inline double coverage_error(const std::vector<Vec2>& pts, const CubicChain& chain,
                             int samples = 64) {
  std::vector<Vec2> poly;
  for (const Cubic& c : chain)
    for (int i = 0; i <= samples; ++i) poly.push_back(c.eval(double(i) / samples));
  double worst = 0;
  for (const Vec2& p : pts) {
    double best = INFINITY;
    for (size_t i = 0; i + 1 < poly.size(); ++i) {
      const Vec2 ab = poly[i + 1] - poly[i];
      const double l2 = dot(ab, ab);
      const double t = l2 > 0 ? std::clamp(dot(p - poly[i], ab) / l2, 0.0, 1.0) : 0.0;
      best = std::min(best, length(p - (poly[i] + t * ab)));
    }
    worst = std::max(worst, best);
  }
  return worst;
}

}  // namespace catoptric::test
