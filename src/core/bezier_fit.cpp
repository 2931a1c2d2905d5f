#include "core/bezier_fit.hpp"

#include <algorithm>
#include <cmath>

namespace catoptric {

namespace {

constexpr int kErrorSamples = 33;
constexpr int kMaxDepth = 40;
constexpr int kReparameterisations = 4;

Vec2 safe_normalize(const Vec2& v, const Vec2& fallback) {
  const double l = length(v);
  return l > 0.0 && std::isfinite(l) ? v / l : fallback;
}

// Derivative at the middle node of the quadratic through a, b, c at chord-length parameters.
Vec2 tangent_mid(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double d1 = std::max(length(b - a), 1e-300), d2 = std::max(length(c - b), 1e-300);
  return safe_normalize(d1 * d1 * (c - b) + d2 * d2 * (b - a), c - a);
}

// Derivative at the first node of the quadratic through a, b, c (one-sided, for corners).
Vec2 tangent_start(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double s1 = std::max(length(b - a), 1e-300), s2 = s1 + length(c - b);
  const Vec2 d =
      a * (-(s1 + s2) / (s1 * s2)) + b * (s2 / (s1 * (s2 - s1))) - c * (s1 / (s2 * (s2 - s1)));
  return safe_normalize(d, b - a);
}

struct Fitter {
  double eps;
  const ProjectToCurve& project;
  CubicChain out;

  double cubic_error(const Cubic& c) const {
    double worst = 0.0;
    for (int i = 1; i < kErrorSamples - 1; ++i) {
      const Vec2 s = c.eval(double(i) / (kErrorSamples - 1));
      const Vec2 q = project(s);
      const double d = length(q - s);
      if (!std::isfinite(d)) return INFINITY;  // no projection: not known to be within eps
      worst = std::max(worst, d);
    }
    return worst;
  }

  // Tangent at a curve point from the projection of two points either side along a guess:
  // the secant of two nearly symmetric curve points is the tangent to second order.
  Vec2 refine_tangent(const Vec2& m, const Vec2& guess, double scale) const {
    const double d = 1e-4 * scale;
    if (!(d > 0.0)) return guess;
    const Vec2 t =
        safe_normalize(project(m + d * guess) - project(m - d * guess), guess);  // NaN-safe
    return dot(t, guess) > 0.5 ? t : guess;  // a jump to another branch: keep the guess
  }

  // Arm lengths by least squares on the points at parameters u (Schneider, Graphics Gems I);
  // false where the system is singular or the arms come out out of range.
  static bool solve_arms(const Vec2& a, const Vec2& ta, const Vec2& b, const Vec2& tb,
                         const std::vector<Vec2>& inner, const std::vector<double>& u, double chord,
                         double& alpha, double& beta) {
    double c00 = 0, c01 = 0, c11 = 0, x0 = 0, x1 = 0;
    for (size_t i = 0; i < inner.size(); ++i) {
      const double t = u[i], s = 1 - t;
      const double b0 = s * s * s, b1 = 3 * s * s * t, b2 = 3 * s * t * t, b3 = t * t * t;
      const Vec2 A1 = ta * b1, A2 = -tb * b2;
      const Vec2 rhs = inner[i] - (a * (b0 + b1) + b * (b2 + b3));
      c00 += dot(A1, A1);
      c01 += dot(A1, A2);
      c11 += dot(A2, A2);
      x0 += dot(A1, rhs);
      x1 += dot(A2, rhs);
    }
    const double det = c00 * c11 - c01 * c01;
    if (!(std::abs(det) > 1e-12 * c00 * c11)) return false;
    const double al = (x0 * c11 - x1 * c01) / det, be = (c00 * x1 - c01 * x0) / det;
    if (!(al > 1e-3 * chord && be > 1e-3 * chord && al < 2 * chord && be < 2 * chord)) return false;
    alpha = al, beta = be;
    return true;
  }

  // Cubic from a to b with the given unit end tangents: the circular-arc rule where there are
  // fewer than two interior points; else least squares on the arm lengths, the points'
  // parameters first by chord length and then moved by Newton steps to their nearest points
  // on the cubic (Schneider's reparameterisation), kReparameterisations times. Chord-length
  // parameters alone put the points late on a convex arc's cubic and its arms come out short:
  // the cubic ran inside its arc by up to the fit tolerance. The cubic with the smaller error
  // (cubic_error) of the first and the last is kept (the first measured only where the last is
  // not within eps).
  // `error`: the kept cubic's cubic_error.
  Cubic make_cubic(const Vec2& a, const Vec2& ta, const Vec2& b, const Vec2& tb,
                   const std::vector<Vec2>& inner, double& error) const {
    const double chord = length(b - a);
    const double cos_t = std::clamp(dot(ta, tb), -1.0, 1.0);
    const double theta = std::acos(cos_t);
    double arm = chord / 3.0;
    if (theta > 1e-6) arm = chord * (2.0 / 3.0) * std::tan(theta / 4.0) / std::sin(theta / 2.0);
    double alpha = arm, beta = arm;
    const auto cubic = [&](double al, double be) {
      return Cubic{{a, a + al * ta, b - be * tb, b}};
    };
    const auto measured = [&](const Cubic& k) {
      error = cubic_error(k);
      return k;
    };
    if (inner.size() < 2) return measured(cubic(alpha, beta));
    std::vector<double> u(inner.size());
    double total = 0;
    Vec2 prev = a;
    for (size_t i = 0; i < inner.size(); ++i) {
      total += length(inner[i] - prev);
      u[i] = total;
      prev = inner[i];
    }
    total += length(b - prev);
    if (!(total > 0.0)) return measured(cubic(alpha, beta));
    for (double& t : u) t /= total;
    solve_arms(a, ta, b, tb, inner, u, chord, alpha, beta);
    const Cubic first = cubic(alpha, beta);
    Cubic c = first;
    for (int k = 0; k < kReparameterisations; ++k) {
      for (size_t i = 0; i < inner.size(); ++i) {
        // Newton on (C(t) - P) . C'(t) = 0.
        const double t = u[i], s = 1 - t;
        const Vec2 p = c.eval(t);
        const Vec2 d1 = 3.0 * (s * s * (c.p[1] - c.p[0]) + 2 * s * t * (c.p[2] - c.p[1]) +
                               t * t * (c.p[3] - c.p[2]));
        const Vec2 d2 =
            6.0 * (s * (c.p[2] - 2.0 * c.p[1] + c.p[0]) + t * (c.p[3] - 2.0 * c.p[2] + c.p[1]));
        const Vec2 e = p - inner[i];
        const double den = dot(d1, d1) + dot(e, d2);
        if (den > 0) u[i] = std::clamp(t - dot(e, d1) / den, 0.0, 1.0);
      }
      if (!solve_arms(a, ta, b, tb, inner, u, chord, alpha, beta)) break;
      c = cubic(alpha, beta);
    }
    error = cubic_error(c);
    if (error <= eps) return c;
    const double first_error = cubic_error(first);
    if (first_error < error) error = first_error, c = first;
    return c;
  }

  void fit(const Vec2& a, const Vec2& ta, const Vec2& b, const Vec2& tb,
           const std::vector<Vec2>& inner, int depth) {
    double error = 0;
    const Cubic c = make_cubic(a, ta, b, tb, inner, error);
    const double chord = length(b - a);
    if (depth >= kMaxDepth || chord == 0.0 || error <= eps) {
      out.push_back(c);
      return;
    }
    Vec2 m, tm;
    std::vector<Vec2> left, right;
    if (!inner.empty()) {
      const size_t k = inner.size() / 2;
      m = inner[k];
      const Vec2 before = k > 0 ? inner[k - 1] : a;
      const Vec2 after = k + 1 < inner.size() ? inner[k + 1] : b;
      tm = tangent_mid(before, m, after);
      left.assign(inner.begin(), inner.begin() + k);
      right.assign(inner.begin() + k + 1, inner.end());
    } else {
      m = project(c.eval(0.5));
      if (!std::isfinite(m.x) || !std::isfinite(m.y)) m = c.eval(0.5);
      tm = tangent_mid(a, m, b);
    }
    tm = refine_tangent(m, tm, chord);
    fit(a, ta, m, tm, left, depth + 1);
    fit(m, tm, b, tb, right, depth + 1);
  }

  // The span pts[0] .. pts.back() (curve points, ends included) from ta to tb in as few cubics
  // as the points allow: each cubic runs from its start to the furthest point it can reach
  // within eps, with the curve's tangent there. That point is found by doubling the reach and
  // then bisecting, so a span of n points costs O(n log n) point visits and a logarithmic
  // number of fits per cubic. Where not even the next point can be reached, that piece is
  // fitted by splitting (fit).
  void fit_fewest(const std::vector<Vec2>& pts, const Vec2& ta, const Vec2& tb) {
    const size_t n = pts.size();
    const auto tangent_at = [&](size_t k) {
      if (k == n - 1) return tb;
      return refine_tangent(pts[k], tangent_mid(pts[k - 1], pts[k], pts[k + 1]),
                            length(pts[k + 1] - pts[k - 1]));
    };
    std::vector<Vec2> inner;
    size_t s = 0;
    Vec2 t0 = ta;
    while (s + 1 < n) {
      struct Reach {
        Cubic cubic;
        Vec2 tangent;
      };
      const auto reaches = [&](size_t e, Reach& r) {
        r.tangent = tangent_at(e);
        inner.assign(pts.begin() + long(s) + 1, pts.begin() + long(e));
        double error = 0;
        r.cubic = make_cubic(pts[s], t0, pts[e], r.tangent, inner, error);
        return length(pts[e] - pts[s]) == 0.0 || error <= eps;
      };
      Reach best;
      size_t lo = s + 1;
      if (!reaches(lo, best)) {
        fit(pts[s], t0, pts[lo], best.tangent, {}, 0);
        s = lo, t0 = best.tangent;
        continue;
      }
      // Double the reach while it holds, then bisect between the last that held and the first
      // that did not.
      size_t hi = n;  // first end known not to hold (n: none known)
      for (size_t step = 2; lo + 1 < n;) {
        const size_t e = std::min(n - 1, s + step);
        Reach r;
        if (!reaches(e, r)) {
          hi = e;
          break;
        }
        lo = e, best = r;
        step *= 2;
      }
      while (hi < n && hi - lo > 1) {
        const size_t mid = lo + (hi - lo) / 2;
        Reach r;
        if (reaches(mid, r))
          lo = mid, best = r;
        else
          hi = mid;
      }
      out.push_back(best.cubic);
      s = lo, t0 = best.tangent;
    }
  }
};

}  // namespace

CubicChain fit_cubic_chain(const std::vector<Vec2>& pts, bool closed, double eps,
                           const ProjectToCurve& project, const std::vector<size_t>& corners_in,
                           bool fewest) {
  Fitter f{eps, project, {}};
  const size_t n = pts.size();
  if (n < 2) return {};
  if (n == 2 && !closed) return {Cubic::line(pts[0], pts[1])};
  auto at = [&](long i) { return pts[size_t(((i % long(n)) + long(n)) % long(n))]; };

  // Break points: the corners, or for a smooth closed curve four evenly spread nodes.
  std::vector<size_t> nodes(corners_in.begin(), corners_in.end());
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  nodes.erase(std::remove_if(nodes.begin(), nodes.end(), [&](size_t i) { return i >= n; }),
              nodes.end());
  std::vector<bool> is_corner(n, false);
  for (size_t i : nodes) is_corner[i] = true;
  if (!closed) {
    is_corner[0] = is_corner[n - 1] = true;
    nodes.insert(nodes.begin(), 0);
    nodes.push_back(n - 1);
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  }
  if (closed && nodes.empty()) {
    const size_t parts = std::min<size_t>(4, n);
    for (size_t k = 0; k < parts; ++k) nodes.push_back(k * n / parts);
  }
  // Tangent leaving node i towards i+1 (out) and arriving from i-1 (in).
  auto tangent_out = [&](size_t i) {
    if (is_corner[i] || (!closed && i == 0)) {
      if (!closed && i + 2 >= n) return safe_normalize(at(long(i) + 1) - at(long(i)), Vec2(1, 0));
      return tangent_start(at(long(i)), at(long(i) + 1), at(long(i) + 2));
    }
    return tangent_mid(at(long(i) - 1), at(long(i)), at(long(i) + 1));
  };
  auto tangent_in = [&](size_t i) {
    if (is_corner[i] || (!closed && i == n - 1)) {
      if (!closed && i < 2) return safe_normalize(at(long(i)) - at(long(i) - 1), Vec2(1, 0));
      return -tangent_start(at(long(i)), at(long(i) - 1), at(long(i) - 2));
    }
    return tangent_mid(at(long(i) - 1), at(long(i)), at(long(i) + 1));
  };
  const size_t spans = closed ? nodes.size() : nodes.size() - 1;
  std::vector<Vec2> t_out(nodes.size()), t_in(nodes.size());
  for (size_t k = 0; k < nodes.size(); ++k) {
    const size_t i = nodes[k];
    const double scale = length(at(long(i) + 1) - at(long(i) - 1));
    t_out[k] = tangent_out(i);
    t_in[k] = tangent_in(i);
    if (!is_corner[i]) {
      t_out[k] = t_in[k] = f.refine_tangent(pts[i], t_out[k], scale);
    } else {
      // One-sided secants to projected points just beside the corner, each kept only if it
      // agrees with the three-point estimate (a projection may jump to the other branch).
      const double d = 1e-5 * scale;
      auto one_sided = [&](const Vec2& guess, double sign) {
        const Vec2 t = safe_normalize(sign * (project(pts[i] + sign * d * guess) - pts[i]), guess);
        return dot(t, guess) > 0.9 ? t : guess;
      };
      if (scale > 0) {
        t_out[k] = one_sided(t_out[k], 1.0);
        t_in[k] = one_sided(t_in[k], -1.0);
      }
    }
  }
  for (size_t k = 0; k < spans; ++k) {
    const size_t i = nodes[k], kn = (k + 1) % nodes.size();
    size_t j = nodes[kn];
    std::vector<Vec2> inner;
    size_t len = closed ? (j + n - i) % n : j - i;
    if (closed && len == 0) len = n;  // a single node: the whole loop
    for (size_t s = 1; s < len; ++s) inner.push_back(pts[(i + s) % n]);
    if (fewest) {
      inner.insert(inner.begin(), pts[i]);
      inner.push_back(pts[j]);
      f.fit_fewest(inner, t_out[k], t_in[kn]);
    } else {
      f.fit(pts[i], t_out[k], pts[j], t_in[kn], inner, 0);
    }
  }
  return f.out;
}

double chain_error(const CubicChain& chain, const ProjectToCurve& project, int samples) {
  double worst = 0.0;
  for (const Cubic& c : chain)
    for (int i = 0; i < samples; ++i) {
      const Vec2 s = c.eval(double(i) / (samples - 1));
      const double d = length(project(s) - s);
      worst = std::isfinite(d) ? std::max(worst, d) : INFINITY;
    }
  return worst;
}

}  // namespace catoptric
