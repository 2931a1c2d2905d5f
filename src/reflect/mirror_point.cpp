#include "reflect/mirror_point.hpp"

#include <algorithm>
#include <cmath>

#include "core/roots.hpp"
#include "scene/camera.hpp"

namespace catoptric {

Viewpoint Viewpoint::of(const Camera& camera) {
  return camera.projection() == Projection::kPerspective ? at(camera.eye())
                                                         : from_direction(-camera.forward());
}

namespace {

constexpr double kEps = 2.220446049250313e-16;
// Slack in the visibility cosines, for rounding: a solution this close to grazing counts.
constexpr double kGrazingSlack = 1e-13;

// f(s) of the planar problem (unit sphere, bisector of eye and target directions at angle 0,
// eye at -gamma, target at +gamma, mirror point at s): the law of reflection is
//   Im[(e - z)(p - z) conj(z)^2] = 0  with |z| = 1,
// which divided by |e| |p| reads f(s) = b sin(gamma + s) - a sin(gamma - s) - sin 2s = 0
// (a = 1/|e|, b = 1/|p|). With tau = tan(s/2) and (1 + tau^2)^2 cleared it is the quartic
//   (a - b) sin(g) tau^4 + (2 (a + b) cos(g) + 4) tau^3 + (2 (a + b) cos(g) - 4) tau
//     + (b - a) sin(g) = 0.
// Valid solutions lie in (-gamma, gamma): the normal line must separate the eye and target
// directions (the incident and reflected rays are on opposite sides of the normal), and a
// point visible from both is less than pi/2 from each. So only tau in [-tan(g/2), tan(g/2)],
// a subset of [-1, 1], is searched.
struct Planar {
  double a, b, g, sg, cg;
  double f(double s) const { return b * std::sin(g + s) - a * std::sin(g - s) - std::sin(2 * s); }
  double df(double s) const {
    return b * std::cos(g + s) + a * std::cos(g - s) - 2 * std::cos(2 * s);
  }
};

}  // namespace

int planar_mirror_angles(double a, double b, double beta, double* t_out) {
  if (!(a >= 0 && a < 1 && b >= 0 && b < 1)) return 0;  // eye or target not outside
  Planar pl{a, b, 0.5 * beta, std::sin(0.5 * beta), std::cos(0.5 * beta)};
  const double c[5] = {(b - a) * pl.sg, 2 * (a + b) * pl.cg - 4, 0.0, 2 * (a + b) * pl.cg + 4,
                       (a - b) * pl.sg};
  const double tmax = std::tan(0.5 * pl.g) * (1 + 1e-12) + 1e-300;
  double tau[4];
  const int nr = roots::poly_roots_in(c, 4, -tmax, tmax, tau);
  int k = 0;
  for (int i = 0; i < nr; ++i) {
    double s = 2 * std::atan(tau[i]);
    // Newton polish on the trigonometric form (better conditioned than the polynomial).
    double fs = pl.f(s);
    for (int it = 0; it < 4 && fs != 0; ++it) {
      const double d = pl.df(s);
      if (d == 0) break;
      const double s2 = s - fs / d, f2 = pl.f(s2);
      if (!(std::fabs(f2) < std::fabs(fs))) break;
      s = s2;
      fs = f2;
    }
    s = std::clamp(s, -pl.g, pl.g);
    // Both the eye and the target on the outer side of the tangent plane.
    if (std::cos(pl.g + s) - a < -kGrazingSlack || std::cos(pl.g - s) - b < -kGrazingSlack)
      continue;
    const double t = pl.g + s;
    bool dup = false;
    for (int j = 0; j < k; ++j) dup |= std::fabs(t_out[j] - t) < 1e-14;
    if (!dup) t_out[k++] = t;
  }
  return k;
}

double reflection_residual(const Vec3& center, double radius, const Viewpoint& eye,
                           const Vec3& point, const Vec3& target) {
  const Vec3 n = (point - center) / radius;
  const Vec3 out = reflect_dir(eye.ray_direction_to(point), n);
  return length(out - normalize(target - point));
}

double reflection_tolerance(const Vec3& center, double radius, const Viewpoint& eye,
                            const Vec3& point, const Vec3& target) {
  const double k = length(center) + radius;
  double t = 1 + k / radius + (length(point) + length(target)) / length(target - point);
  if (!eye.at_infinity) t += (length(point) + length(eye.point)) / length(eye.point - point);
  return 64 * kEps * t;
}

MirrorSolutions mirror_point(const Vec3& center, double radius, const Viewpoint& eye,
                             const Vec3& target) {
  MirrorSolutions out;
  const Vec3 u = -eye.ray_direction_to(center);  // from the centre towards the eye
  const double a = radius * eye.inverse_distance(center);
  const Vec3 p = target - center;
  const double dp = length(p);
  const double b = radius / dp;
  const Vec3 perp = p - dot(p, u) * u;
  const double sin_part = length(perp);
  const double beta = std::atan2(sin_part, dot(p, u));
  Vec3 v;
  if (sin_part > 0) {
    v = perp / sin_part;
  } else {
    // Collinear: any plane through the line. Same side: t = 0 below, the facing point.
    // Opposite side (beta = pi): no valid solution, the planar solver finds none.
    const Vec3 any = std::fabs(u.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    v = normalize(any - dot(any, u) * u);
  }
  double t[4];
  const int k = planar_mirror_angles(a, b, beta, t);
  for (int i = 0; i < k; ++i) {
    const Vec3 n = std::cos(t[i]) * u + std::sin(t[i]) * v;
    const Vec3 m = center + radius * n;
    out.s[out.count++] = {m, n, reflection_residual(center, radius, eye, m, target)};
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// Chains: Newton on the law of reflection at every mirror.

namespace {

struct Chart {  // a point of a sphere as normalize(n0 + x e1 + y e2)
  Vec3 n0, e1, e2;
  static Chart at(const Vec3& n) {
    const Vec3 any = std::fabs(n.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    const Vec3 e1 = normalize(cross(n, any));
    return {n, e1, cross(n, e1)};
  }
  Vec3 normal(double x, double y) const { return normalize(n0 + x * e1 + y * e2); }
};

// Tangential parts of (unit towards previous + unit towards next) at every mirror: zero iff
// the law of reflection holds (given both on the outer side). 2 per mirror, in the charts.
void chain_residual(const Viewpoint& eye, const std::vector<MirrorSphere>& sp, const Vec3& target,
                    const std::vector<Vec3>& m, const std::vector<Chart>& charts, double* r) {
  const size_t n = sp.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec3 to_prev = i == 0 ? -eye.ray_direction_to(m[0]) : normalize(m[i - 1] - m[i]);
    const Vec3 to_next = normalize((i + 1 == n ? target : m[i + 1]) - m[i]);
    const Vec3 s = to_prev + to_next;
    const Vec3 nrm = (m[i] - sp[i].center) / sp[i].radius;
    // Tangent basis at the current point: the chart's, made orthogonal to the normal.
    const Vec3 t1 = normalize(charts[i].e1 - dot(charts[i].e1, nrm) * nrm);
    const Vec3 t2 = cross(nrm, t1);
    r[2 * i] = dot(s, t1);
    r[2 * i + 1] = dot(s, t2);
  }
}

// Solves A x = b (dense, partial pivoting); false when singular.
bool solve_dense(std::vector<double>& a, std::vector<double>& b, int n) {
  for (int c = 0; c < n; ++c) {
    int piv = c;
    for (int r = c + 1; r < n; ++r)
      if (std::fabs(a[r * n + c]) > std::fabs(a[piv * n + c])) piv = r;
    if (a[piv * n + c] == 0) return false;
    if (piv != c) {
      for (int k = 0; k < n; ++k) std::swap(a[c * n + k], a[piv * n + k]);
      std::swap(b[c], b[piv]);
    }
    for (int r = c + 1; r < n; ++r) {
      const double f = a[r * n + c] / a[c * n + c];
      if (f == 0) continue;
      for (int k = c; k < n; ++k) a[r * n + k] -= f * a[c * n + k];
      b[r] -= f * b[c];
    }
  }
  for (int c = n - 1; c >= 0; --c) {
    double s = b[c];
    for (int k = c + 1; k < n; ++k) s -= a[c * n + k] * b[k];
    b[c] = s / a[c * n + c];
  }
  return true;
}

double norm_inf(const double* r, int n) {
  double m = 0;
  for (int i = 0; i < n; ++i) m = std::max(m, std::fabs(r[i]));
  return m;
}

}  // namespace

ChainSolution mirror_chain(const Viewpoint& eye, const std::vector<MirrorSphere>& sp,
                           const Vec3& target, const std::vector<Vec3>& initial) {
  ChainSolution sol;
  const int n = int(sp.size());
  if (n == 0) return sol;
  std::vector<Vec3> m(n);
  if (int(initial.size()) == n) {
    for (int i = 0; i < n; ++i)
      m[i] = sp[i].center + sp[i].radius * normalize(initial[i] - sp[i].center);
  } else {
    // Greedy start: each mirror reflects towards the next mirror's centre (the last one
    // towards the target), from the previous mirror point.
    Viewpoint from = eye;
    for (int i = 0; i < n; ++i) {
      const Vec3 aim = i + 1 < n ? sp[i + 1].center : target;
      const MirrorSolutions s = mirror_point(sp[i].center, sp[i].radius, from, aim);
      if (s.empty()) {
        const Vec3 towards = from.at_infinity ? from.toward_eye : from.point - sp[i].center;
        m[i] = sp[i].center + sp[i].radius * normalize(towards + (aim - sp[i].center));
      } else {
        m[i] = s[0].point;
      }
      from = Viewpoint::at(m[i]);
    }
  }
  const int dim = 2 * n;
  std::vector<Chart> charts(n);
  std::vector<double> r(dim), r2(dim), jac(dim * dim), step(dim);
  std::vector<Vec3> trial(n);
  const auto place = [&](const std::vector<double>& x, double scale, std::vector<Vec3>& out) {
    for (int i = 0; i < n; ++i)
      out[i] =
          sp[i].center + sp[i].radius * charts[i].normal(scale * x[2 * i], scale * x[2 * i + 1]);
  };
  std::vector<double> zero(dim, 0.0), x(dim);
  for (int it = 0; it < 60; ++it) {
    for (int i = 0; i < n; ++i) charts[i] = Chart::at(normalize(m[i] - sp[i].center));
    chain_residual(eye, sp, target, m, charts, r.data());
    const double rn = norm_inf(r.data(), dim);
    sol.iterations = it;
    if (rn < 1e-15) break;
    // Jacobian by central differences in the chart coordinates.
    const double h = 1e-7;
    for (int j = 0; j < dim; ++j) {
      x = zero;
      x[j] = h;
      place(x, 1.0, trial);
      chain_residual(eye, sp, target, trial, charts, r2.data());
      x[j] = -h;
      place(x, 1.0, trial);
      chain_residual(eye, sp, target, trial, charts, step.data());
      for (int i = 0; i < dim; ++i) jac[i * dim + j] = (r2[i] - step[i]) / (2 * h);
    }
    step = r;
    for (double& v : step) v = -v;
    if (!solve_dense(jac, step, dim)) break;
    // Damped step: halve until the residual decreases.
    double lambda = 1.0;
    bool moved = false;
    for (int k = 0; k < 40; ++k, lambda *= 0.5) {
      place(step, lambda, trial);
      chain_residual(eye, sp, target, trial, charts, r2.data());
      if (norm_inf(r2.data(), dim) < rn) {
        m = trial;
        moved = true;
        break;
      }
    }
    if (!moved) break;
  }
  sol.points = m;
  bool ok = true;
  for (int i = 0; i < n; ++i) {
    const Viewpoint from = i == 0 ? eye : Viewpoint::at(m[i - 1]);
    const Vec3 to = i + 1 == n ? target : m[i + 1];
    const Vec3 nrm = (m[i] - sp[i].center) / sp[i].radius;
    const Vec3 back = from.at_infinity ? from.toward_eye : from.point - m[i];
    if (dot(back, nrm) <= 0 || dot(to - m[i], nrm) <= 0) ok = false;
    const double res = reflection_residual(sp[i].center, sp[i].radius, from, m[i], to);
    sol.max_residual = std::max(sol.max_residual, res);
    if (res > reflection_tolerance(sp[i].center, sp[i].radius, from, m[i], to)) ok = false;
  }
  sol.ok = ok;
  return sol;
}

}  // namespace catoptric
