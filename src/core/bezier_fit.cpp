#include "core/bezier_fit.hpp"

#include <algorithm>
#include <cmath>

namespace catoptric {

namespace {

constexpr int kErrorSamples = 33;
constexpr int kMaxDepth = 40;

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

  // Cubic from a to b with the given unit end tangents. Least squares on the arm lengths
  // (Schneider, Graphics Gems I) when there are interior points, else the circular-arc rule.
  Cubic make_cubic(const Vec2& a, const Vec2& ta, const Vec2& b, const Vec2& tb,
                   const std::vector<Vec2>& inner) const {
    const double chord = length(b - a);
    const double cos_t = std::clamp(dot(ta, tb), -1.0, 1.0);
    const double theta = std::acos(cos_t);
    double arm = chord / 3.0;
    if (theta > 1e-6) arm = chord * (2.0 / 3.0) * std::tan(theta / 4.0) / std::sin(theta / 2.0);
    double alpha = arm, beta = arm;
    if (inner.size() >= 2) {
      std::vector<double> u(inner.size() + 2, 0.0);
      Vec2 prev = a;
      for (size_t i = 0; i < inner.size(); ++i) {
        u[i + 1] = u[i] + length(inner[i] - prev);
        prev = inner[i];
      }
      u.back() = u[inner.size()] + length(b - prev);
      const double total = u.back();
      if (total > 0.0) {
        double c00 = 0, c01 = 0, c11 = 0, x0 = 0, x1 = 0;
        for (size_t i = 0; i < inner.size(); ++i) {
          const double t = u[i + 1] / total, s = 1 - t;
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
        if (std::abs(det) > 1e-12 * c00 * c11) {
          const double al = (x0 * c11 - x1 * c01) / det, be = (c00 * x1 - c01 * x0) / det;
          if (al > 1e-3 * chord && be > 1e-3 * chord && al < 2 * chord && be < 2 * chord) {
            alpha = al;
            beta = be;
          }
        }
      }
    }
    return {{a, a + alpha * ta, b - beta * tb, b}};
  }

  void fit(const Vec2& a, const Vec2& ta, const Vec2& b, const Vec2& tb,
           const std::vector<Vec2>& inner, int depth) {
    const Cubic c = make_cubic(a, ta, b, tb, inner);
    const double chord = length(b - a);
    if (depth >= kMaxDepth || chord == 0.0 || cubic_error(c) <= eps) {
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
};

}  // namespace

CubicChain fit_cubic_chain(const std::vector<Vec2>& pts, bool closed, double eps,
                           const ProjectToCurve& project, const std::vector<size_t>& corners_in) {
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
    f.fit(pts[i], t_out[k], pts[j], t_in[kn], inner, 0);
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
