#include "reflect/spline.hpp"

#include <algorithm>
#include <cmath>

#include "core/roots.hpp"

namespace catoptric {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct KeyPoint {
  double tau;
  Vec3 t, dt;  // silhouette point and d/dtau
  Vec2 y, dy;  // its reflection in the image and d/dtau
};

struct SplineBuilder {
  const Level1Reflection& g;
  const SplineOptions& opt;
  SplineResult& res;
  Vec3 c;  // S's centre
  double rho;
  Vec3 w, e1, e2;  // w: direction of the reflected ray reaching C; e1, e2 around it
  double lambda0;  // tangent-cone angle from the mirror point of C
  CubicChain chain;
  std::vector<Vec2> points;
  bool failed = false;

  bool image_of(const Vec3& x, Vec2& y) {
    ++res.mirror_point_calls;
    const MirrorSolutions s = mirror_point(g.mirror_center(), g.mirror_radius(), g.viewpoint(), x);
    if (s.empty()) return false;
    y = g.camera().project(s[0].point);
    return true;
  }

  // The silhouette point on the meridian at tau: sigma(lambda) = cos of the angle between
  // S's normal at T and the mirror ray arriving at T, zero on the silhouette.
  bool silhouette(double tau, Vec3& out) {
    const Vec3 e = std::cos(tau) * e1 + std::sin(tau) * e2;
    bool ok = true;
    const auto point = [&](double lambda) {
      return c + rho * (-std::cos(lambda) * w + std::sin(lambda) * e);
    };
    const auto sigma = [&](double lambda) {
      const Vec3 t = point(lambda);
      ++res.mirror_point_calls;
      const MirrorSolutions s =
          mirror_point(g.mirror_center(), g.mirror_radius(), g.viewpoint(), t);
      if (s.empty()) {
        ok = false;
        return 1.0;
      }
      return dot((t - c) / rho, normalize(t - s[0].point));
    };
    const double s0 = sigma(lambda0);
    if (!ok) return false;
    double lo = lambda0, hi = lambda0, flo = s0, fhi = s0;
    // Expand towards the sign change: sigma < 0 on the side facing the mirror.
    for (double step = 0.02; (flo < 0) == (fhi < 0) && flo != 0; step *= 2) {
      if (s0 < 0) {
        lo = hi;
        flo = fhi;
        hi = std::min(kPi - 1e-12, lambda0 + step);
        fhi = sigma(hi);
        if (hi >= kPi - 1e-12 && fhi < 0) return false;
      } else {
        hi = lo;
        fhi = flo;
        lo = std::max(1e-12, lambda0 - step);
        flo = sigma(lo);
        if (lo <= 1e-12 && flo > 0) return false;
      }
      if (!ok) return false;
    }
    const double lambda = roots::bracketed(sigma, lo, hi, flo, fhi);
    if (!ok) return false;
    out = point(lambda);
    return true;
  }

  bool key(double tau, KeyPoint& k) {
    const double h = 1e-6;
    Vec3 a, b;
    if (!silhouette(tau, k.t) || !silhouette(tau - h, a) || !silhouette(tau + h, b)) return false;
    k.tau = tau;
    k.dt = (b - a) / (2 * h);
    Vec2 ya, yb;
    if (!image_of(k.t, k.y)) return false;
    if (opt.reflect_tangents) {
      if (!image_of(a, ya) || !image_of(b, yb)) return false;
      k.dy = (yb - ya) / (2 * h);
    }
    return true;
  }

  // Distance from q to the true contour along n (unit), or infinity if not found.
  double distance(Vec2 q, Vec2 n, double reach) const {
    Vec2 x(0.0);
    return g.project_along(q, n, reach, x) ? length(x - q) : INFINITY;
  }

  double cubic_error(const Cubic& cb) const {
    const double reach = std::max(8 * opt.eps, 0.25 * length(cb.p[3] - cb.p[0]));
    double worst = 0;
    for (int i = 1; i <= opt.error_samples; ++i) {
      const double t = double(i) / (opt.error_samples + 1);
      const Vec2 d = cb.derivative(t);
      if (!(length(d) > 0)) return INFINITY;
      worst = std::max(worst, distance(cb.eval(t), Vec2(-d.y, d.x) / length(d), reach));
    }
    return worst;
  }

  void segment(const KeyPoint& a, const KeyPoint& b, int depth) {
    if (failed) return;
    const double dtau = b.tau - a.tau;
    Cubic cb;
    bool ok = true;
    if (opt.reflect_tangents) {
      cb = {{a.y, a.y + a.dy * (dtau / 3), b.y - b.dy * (dtau / 3), b.y}};
    } else {
      const Vec3 x1 = a.t + a.dt * (dtau / 3), x2 = b.t - b.dt * (dtau / 3);
      Vec2 y1, y2;
      ok = image_of(x1, y1) && image_of(x2, y2);
      cb = {{a.y, y1, y2, b.y}};
    }
    const double err = ok ? cubic_error(cb) : INFINITY;
    // 0.9 eps at the samples leaves room for the bulge between them (as in level1.cpp).
    if (ok && (err <= 0.9 * opt.eps || depth >= opt.max_depth)) {
      res.max_error = std::max(res.max_error, err);
      chain.push_back(cb);
      points.push_back(a.y);
      return;
    }
    if (depth >= opt.max_depth) {
      failed = true;
      res.diagnostic = "a control point of the silhouette is in O's shadow";
      return;
    }
    KeyPoint m;
    if (!key(0.5 * (a.tau + b.tau), m)) {
      failed = true;
      res.diagnostic = "the silhouette leaves the part of S that O reflects";
      return;
    }
    segment(a, m, depth + 1);
    segment(m, b, depth + 1);
  }
};

}  // namespace

SplineResult level1_spline(const Level1Reflection& g, const SplineOptions& opt) {
  SplineResult res;
  if (g.rim_clearance(g.phi_of_reflected_center()) < 0) {
    res.diagnostic =
        "the reflection reaches O's outline (S partly in O's shadow): not handled by the spline "
        "method";
    return res;
  }
  const Vec3 c = g.reflected_center();
  const MirrorSolutions mc = mirror_point(g.mirror_center(), g.mirror_radius(), g.viewpoint(), c);
  ++res.mirror_point_calls;
  if (mc.empty()) {
    res.diagnostic = "S's centre is in O's shadow: no reflected centre to start from";
    return res;
  }
  const Vec3 w = normalize(c - mc[0].point);
  const Vec3 any = std::fabs(w.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  const Vec3 e1 = normalize(cross(w, any));
  SplineBuilder b{g,
                  opt,
                  res,
                  c,
                  g.reflected_radius(),
                  w,
                  e1,
                  cross(w, e1),
                  std::acos(std::min(1.0, g.reflected_radius() / length(c - mc[0].point))),
                  {},
                  {},
                  false};
  const int n = std::max(3, opt.initial_segments);
  std::vector<KeyPoint> keys(n + 1);
  for (int i = 0; i <= n; ++i) {
    if (i == n) {
      keys[n] = keys[0];
      keys[n].tau = 2 * kPi;
    } else if (!b.key(2 * kPi * i / n, keys[i])) {
      res.diagnostic = "the silhouette leaves the part of S that O reflects";
      return res;
    }
  }
  for (int i = 0; i < n && !b.failed; ++i) b.segment(keys[i], keys[i + 1], 0);
  if (b.failed) return res;
  // Counter-clockwise like the numerical algorithm's outer loops.
  double area = 0;
  for (size_t i = 0; i < b.points.size(); ++i) {
    const Vec2 &p = b.points[i], &q = b.points[(i + 1) % b.points.size()];
    area += p.x * q.y - p.y * q.x;
  }
  if (area < 0) {
    std::reverse(b.chain.begin(), b.chain.end());
    for (Cubic& cb : b.chain) std::reverse(cb.p.begin(), cb.p.end());
    std::reverse(b.points.begin(), b.points.end());
  }
  res.component.points = std::move(b.points);
  res.component.beziers = std::move(b.chain);
  res.ok = true;
  return res;
}

std::vector<ContourComponent> level1_contour_spline(const Scene& scene, int reflected, int mirror,
                                                    double eps) {
  const Level1Reflection g(scene, reflected, mirror);
  SplineOptions opt;
  opt.eps = eps;
  SplineResult r = level1_spline(g, opt);
  if (!r.ok) return {};
  return {std::move(r.component)};
}

}  // namespace catoptric
