// The reference for level-1 contours, independent of src/reflect: membership of R(SO) from
// the reference ray tracer (RayTracer::chain on a scene holding only O and S: the eye ray hits
// O first and its mirror ray hits S next), boundary points by bisection along lines.
// (tests/contour/contour_oracle.hpp re-derives the forced chain from the spec instead; this
// one asks the tracer every renderer is checked against.)
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "geometry/bezier.hpp"
#include "render/raytrace.hpp"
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
      : scene_(two_spheres), mirror_only_(mirror_only(two_spheres)), rt_(scene_, 1),
        rt_mirror_(mirror_only_, 0) {}
  const Scene& scene() const { return scene_; }

  // 1: in R(SO); 0: not; -1: unknown (S itself is the first hit and hides O there).
  int classify(Vec2 p) const {
    thread_local std::vector<ChainHit> hits;
    rt_mirror_.chain(p.x, p.y, hits);  // off O's image the answer is "not", whatever S does
    if (hits.empty()) return 0;
    rt_.chain(p.x, p.y, hits);
    if (hits[0].sphere == 1) return -1;
    return hits.size() >= 2 && hits[1].sphere == 1 ? 1 : 0;
  }

  // Boundary point between a and b (known, different classes) by bisection to the last bit.
  bool bisect(Vec2 a, Vec2 b, Vec2& out) const {
    const int ca = classify(a), cb = classify(b);
    if (ca < 0 || cb < 0 || ca == cb) return false;
    for (int i = 0; i < 200; ++i) {
      const Vec2 m = 0.5 * (a + b);
      if (m == a || m == b) break;
      const int cm = classify(m);
      if (cm < 0) return false;
      (cm == ca ? a : b) = m;
    }
    out = 0.5 * (a + b);
    return true;
  }

  // Distance from p to the boundary crossing of the line p + s n nearest to p, |s| <= reach
  // (expanding bracket from reach * 1e-7, then bisection); -1 when none is found or an unknown
  // sample is met.
  double distance_along(Vec2 p, Vec2 n, double reach) const {
    const int c0 = classify(p);
    if (c0 < 0) return -1;
    for (double h = reach * 1e-7; h <= reach; h *= 2) {
      for (double sgn : {1.0, -1.0}) {
        const Vec2 q = p + sgn * h * n;
        const int cq = classify(q);
        if (cq < 0) return -1;
        if (cq != c0) {
          Vec2 x;
          if (!bisect(p, q, x)) return -1;
          return length(x - p);
        }
      }
    }
    return -1;
  }

 private:
  static Scene mirror_only(Scene s) {
    s.spheres.resize(1);
    return s;
  }
  Scene scene_, mirror_only_;
  RayTracer rt_, rt_mirror_;
};

struct OracleError {
  double max = 0;    // largest distance to the oracle's boundary
  int checked = 0;   // points measured
  int skipped = 0;   // points the oracle could not bracket (hidden by S, or none in reach)
};

// Contour points against the oracle, along the normals of the closed polyline.
inline OracleError point_error(const Level1Oracle& oracle, const std::vector<Vec2>& pts,
                               double reach) {
  OracleError e;
  const size_t n = pts.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2 t = pts[(i + 1) % n] - pts[(i + n - 1) % n];
    if (length(t) == 0) continue;
    const double d = oracle.distance_along(pts[i], Vec2(-t.y, t.x) / length(t), reach);
    if (d < 0) {
      ++e.skipped;
      continue;
    }
    ++e.checked;
    e.max = std::max(e.max, d);
  }
  return e;
}

// `samples` points per cubic against the oracle, along the cubic's normal.
inline OracleError chain_error(const Level1Oracle& oracle, const CubicChain& chain, int samples,
                               double reach) {
  OracleError e;
  for (const Cubic& c : chain) {
    for (int i = 0; i < samples; ++i) {
      const double t = (i + 0.5) / samples;
      const Vec2 d = c.derivative(t);
      if (length(d) == 0) continue;
      const double dist = oracle.distance_along(c.eval(t), Vec2(-d.y, d.x) / length(d), reach);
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

}  // namespace catoptric::test
