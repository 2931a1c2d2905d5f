// Affine arithmetic in two noise symbols (Stolfi and de Figueiredo, "Self-validated numerical
// methods and applications", 1997): a quantity over an image-plane box
// [cx - hx, cx + hx] x [cy - hy, cy + hy] is  c + a ex + b ey + r e,  with ex, ey the box's own
// coordinates scaled to [-1, 1] and e an anonymous noise in [-1, 1] that collects every
// nonlinear and rounding error. Unlike interval arithmetic it keeps the first-order correlation
// of every quantity with the position in the box, so the dependency problem stays of second
// order through a whole ray chain: the enclosure of a smooth function over a box of size h is
// its linear part plus O(h^2).
//
// Conservative: every operation's floating-point rounding is bounded (2^-51 of the magnitudes
// involved, plus 2^-1000 for results near the subnormal range) and added to r, so the form
// encloses the exact value for every point of the box (docs/region-culling.md).
#pragma once

#include <algorithm>
#include <cmath>

#include "core/interval.hpp"

namespace catoptric {

struct Affine {
  double c = 0, a = 0, b = 0, r = 0;

  Affine() = default;
  Affine(double v) : c(v) {}  // NOLINT: exact constants promote implicitly
  Affine(double c_, double a_, double b_, double r_) : c(c_), a(a_), b(b_), r(r_) {}
  // The box coordinate [lo, hi] as a form in its own noise symbol (0: ex, 1: ey).
  static Affine coordinate(double lo, double hi, int axis) {
    const double c = 0.5 * (lo + hi), h = 0.5 * (hi - lo);
    const double r = std::fabs(c) * 0x1p-51 + std::fabs(h) * 0x1p-51 + 0x1p-1000;
    return axis == 0 ? Affine(c, h, 0, r) : Affine(c, 0, h, r);
  }

  double radius() const { return std::fabs(a) + std::fabs(b) + r; }
  Interval range() const {
    const double w = radius();
    return {interval_detail::down(c - w), interval_detail::up(c + w)};
  }
};

namespace affine_detail {
// A bound on the rounding error of a result of magnitude |v| (round to nearest, 2^-53 |v|, with
// margin), plus the smallest normal-range term.
inline double err(double v) { return std::fabs(v) * 0x1p-51 + 0x1p-1000; }
inline double up(double v) { return v + err(v); }  // rounds a non-negative bound upwards
// A sum of a dozen or so non-negative terms, each computed with a few roundings, rounded
// upwards: its computed value is within 16 units of the last place of the exact one
// (each of at most 15 operations on non-negative numbers adds at most 2^-53 relative).
inline double up_sum(double v) { return v * (1 + 0x1p-49) + 0x1p-1000; }

// f over [lo, hi] as the Chebyshev line alpha x + zeta, within delta (f convex or concave on the
// range): the secant through the end points, shifted half way towards the tangent parallel to it.
inline Affine linearise(const Affine& x, double alpha, double zeta, double delta) {
  const double ax = alpha * x.c, c = ax + zeta, a = alpha * x.a, b = alpha * x.b;
  // The roundings of alpha x.c, of its sum with zeta and of a and b: each at most 2^-53 of its
  // result's magnitude (2^-51 here), and of the two terms of c.
  const double rounding = 0x1p-51 * (std::fabs(c) + std::fabs(a) + std::fabs(b) + std::fabs(ax) + std::fabs(zeta));
  return {c, a, b, up_sum(std::fabs(alpha) * x.r + delta + rounding)};
}
}  // namespace affine_detail

inline Affine operator+(const Affine& x, const Affine& y) {
  const double c = x.c + y.c, a = x.a + y.a, b = x.b + y.b;
  // Each sum rounds by at most 2^-53 of its magnitude (2^-51 here).
  return {c, a, b, affine_detail::up_sum(x.r + y.r + 0x1p-51 * (std::fabs(c) + std::fabs(a) + std::fabs(b)))};
}
inline Affine operator-(const Affine& x) { return {-x.c, -x.a, -x.b, x.r}; }
inline Affine operator-(const Affine& x, const Affine& y) { return x + (-y); }

inline Affine operator*(const Affine& x, const Affine& y) {
  const double c = x.c * y.c, a = x.c * y.a + y.c * x.a, b = x.c * y.b + y.c * x.b;
  const double xc = std::fabs(x.c), yc = std::fabs(y.c);
  const double xl = std::fabs(x.a) + std::fabs(x.b), yl = std::fabs(y.a) + std::fabs(y.b);
  // The product of the two non-constant parts is bounded by the product of their radii; each
  // constant times the other's remainder; and the roundings: c's product, and a's and b's two
  // products and a sum each, each at most 2^-53 of the magnitudes involved (2^-51 here), which
  // for a and b together are at most 2 (|x.c| yl + |y.c| xl).
  const double rounding = 0x1p-51 * (std::fabs(c) + 2 * (xc * yl + yc * xl));
  return {c, a, b, affine_detail::up_sum(xc * y.r + yc * x.r + (xl + x.r) * (yl + y.r) + rounding)};
}

inline Affine square(const Affine& x) { return x * x; }

// sqrt over the non-negative part of x's range (the caller has established that only x >= 0
// matters). Concave: the Chebyshev line lies between the secant and the parallel tangent.
inline Affine sqrt_nonneg(const Affine& x) {
  const Interval rg = x.range();
  const double lo = std::max(rg.lo, 0.0), hi = std::max(rg.hi, 0.0);
  if (hi <= lo) return Affine(std::sqrt(lo), 0, 0, affine_detail::err(std::sqrt(lo)) + affine_detail::up(std::sqrt(hi) - std::sqrt(lo)));
  const double slo = std::sqrt(lo), shi = std::sqrt(hi);
  const double alpha = (shi - slo) / (hi - lo);                // secant slope
  const double xt = 0.25 / (alpha * alpha);                    // where sqrt' = alpha
  const double gap = (std::sqrt(xt) - (slo + alpha * (xt - lo)));  // tangent above the secant
  // On [lo, hi]: secant <= sqrt <= secant + gap.
  // Margin for the rounding of the line's own coefficients.
  const double delta = 0.5 * std::fabs(gap) + 1e-14 * (shi + std::fabs(alpha) * hi + slo);
  const double zeta = slo - alpha * lo + 0.5 * gap;
  Affine out = affine_detail::linearise(x, alpha, zeta, delta);
  // x below 0 (rays that miss) is not enclosed; the range is at least clamped below by 0.
  return out;
}

// 1 / x for x's range within (0, inf) or (-inf, 0); the whole line otherwise.
inline Affine reciprocal(const Affine& x) {
  const Interval rg = x.range();
  if (rg.lo <= 0 && rg.hi >= 0) return Affine(0, 0, 0, HUGE_VAL);
  const bool negative = rg.hi < 0;
  const double lo = negative ? -rg.hi : rg.lo, hi = negative ? -rg.lo : rg.hi;
  double alpha, zeta, delta;
  if (hi <= lo * (1 + 1e-15)) {
    alpha = 0, zeta = 1 / lo, delta = affine_detail::up(1 / lo - 1 / hi) + affine_detail::err(1 / lo);
  } else {
    // Convex: the secant lies above 1/x by at most its gap at sqrt(lo hi).
    alpha = -1 / (lo * hi);
    const double xt = std::sqrt(lo * hi);
    const double gap = (1 / lo + alpha * (xt - lo)) - 1 / xt;
    delta = 0.5 * std::fabs(gap) + 1e-14 * (1 / lo + std::fabs(alpha) * hi);
    zeta = 1 / lo - alpha * lo - 0.5 * gap;
  }
  const Affine xs = negative ? -x : x;
  const Affine out = affine_detail::linearise(xs, alpha, zeta, delta);
  return negative ? -out : out;
}

inline Affine operator/(const Affine& x, const Affine& y) { return x * reciprocal(y); }

}  // namespace catoptric
