// Interval arithmetic with outward rounding: every operation returns an interval that contains
// the exact result of the operation on any points of its operand intervals.
//
// Rounding: the floating-point result r of +, -, *, / or sqrt (round to nearest) is within
// 2^-53 |r| of the exact value (normal range). Each bound is moved outwards by 2^-51 |r| plus
// 2^-1000 (which also covers results in the subnormal range), so the interval holds the exact
// value with a margin of three half-ulps: the proof that a pruning bound is conservative can
// then treat interval arithmetic as exact (docs/region-culling.md).
#pragma once

#include <algorithm>
#include <cmath>

namespace catoptric {

struct Interval {
  double lo = 0, hi = 0;

  Interval() = default;
  constexpr Interval(double v) : lo(v), hi(v) {}  // NOLINT: exact constants promote implicitly
  constexpr Interval(double l, double h) : lo(l), hi(h) {}

  bool contains(double v) const { return lo <= v && v <= hi; }
  bool empty() const { return !(lo <= hi); }
  double width() const { return hi - lo; }
  double mid() const { return 0.5 * (lo + hi); }
};

namespace interval_detail {
inline double down(double r) { return r - (std::fabs(r) * 0x1p-51 + 0x1p-1000); }
inline double up(double r) { return r + (std::fabs(r) * 0x1p-51 + 0x1p-1000); }
}  // namespace interval_detail

inline Interval operator+(Interval a, Interval b) {
  return {interval_detail::down(a.lo + b.lo), interval_detail::up(a.hi + b.hi)};
}
inline Interval operator-(Interval a, Interval b) {
  return {interval_detail::down(a.lo - b.hi), interval_detail::up(a.hi - b.lo)};
}
inline Interval operator-(Interval a) { return {-a.hi, -a.lo}; }

inline Interval operator*(Interval a, Interval b) {
  const double p1 = a.lo * b.lo, p2 = a.lo * b.hi, p3 = a.hi * b.lo, p4 = a.hi * b.hi;
  return {interval_detail::down(std::min(std::min(p1, p2), std::min(p3, p4))),
          interval_detail::up(std::max(std::max(p1, p2), std::max(p3, p4)))};
}

// Division by an interval that may contain 0 gives the whole line.
inline Interval operator/(Interval a, Interval b) {
  if (b.lo <= 0 && b.hi >= 0) return {-HUGE_VAL, HUGE_VAL};
  const double q1 = a.lo / b.lo, q2 = a.lo / b.hi, q3 = a.hi / b.lo, q4 = a.hi / b.hi;
  return {interval_detail::down(std::min(std::min(q1, q2), std::min(q3, q4))),
          interval_detail::up(std::max(std::max(q1, q2), std::max(q3, q4)))};
}

// x^2, tighter than x * x when x straddles 0.
inline Interval square(Interval a) {
  const double l = a.lo * a.lo, h = a.hi * a.hi;
  if (a.lo >= 0) return {interval_detail::down(l), interval_detail::up(h)};
  if (a.hi <= 0) return {interval_detail::down(h), interval_detail::up(l)};
  return {0.0, interval_detail::up(std::max(l, h))};
}

// sqrt over the non-negative part of a (the caller has established that only a >= 0 matters).
inline Interval sqrt_nonneg(Interval a) {
  const double l = std::sqrt(std::max(a.lo, 0.0)), h = std::sqrt(std::max(a.hi, 0.0));
  return {std::max(0.0, interval_detail::down(l)), interval_detail::up(h)};
}

inline Interval hull(Interval a, Interval b) { return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)}; }
// Intersection; empty() when disjoint.
inline Interval meet(Interval a, Interval b) { return {std::max(a.lo, b.lo), std::min(a.hi, b.hi)}; }
inline Interval max(Interval a, double b) { return {std::max(a.lo, b), std::max(a.hi, b)}; }

// A 3-vector of intervals.
struct IVec3 {
  Interval x, y, z;
};
inline IVec3 operator+(const IVec3& a, const IVec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline IVec3 operator-(const IVec3& a, const IVec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline IVec3 operator*(Interval s, const IVec3& a) { return {s * a.x, s * a.y, s * a.z}; }
inline Interval dot(const IVec3& a, const IVec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Interval norm2(const IVec3& a) { return square(a.x) + square(a.y) + square(a.z); }

// An interval with interval enclosures of its partial derivatives in the image-plane x and y
// over a box: evaluating a function on IDual(box) encloses its value and its gradient over the
// whole box, which gives the mean-value form f(box) in f(c) + f_x(box) [x - cx] + f_y(box) [y - cy],
// tight to second order where the natural interval is only tight to first.
struct IDual {
  Interval v, dx, dy;
  IDual() = default;
  IDual(double c) : v(c), dx(0.0), dy(0.0) {}  // NOLINT: constants promote implicitly
  IDual(Interval value, Interval gx, Interval gy) : v(value), dx(gx), dy(gy) {}
};
inline IDual operator+(const IDual& a, const IDual& b) { return {a.v + b.v, a.dx + b.dx, a.dy + b.dy}; }
inline IDual operator-(const IDual& a, const IDual& b) { return {a.v - b.v, a.dx - b.dx, a.dy - b.dy}; }
inline IDual operator-(const IDual& a) { return {-a.v, -a.dx, -a.dy}; }
inline IDual operator*(const IDual& a, const IDual& b) {
  return {a.v * b.v, a.dx * b.v + a.v * b.dx, a.dy * b.v + a.v * b.dy};
}
inline IDual operator/(const IDual& a, const IDual& b) {
  const Interval q = a.v / b.v;
  return {q, (a.dx - q * b.dx) / b.v, (a.dy - q * b.dy) / b.v};
}
inline IDual square(const IDual& a) {
  const Interval two_v = Interval(2.0) * a.v;
  return {square(a.v), two_v * a.dx, two_v * a.dy};
}
// sqrt over the non-negative part; the derivative is unbounded where the value may reach 0.
inline IDual sqrt_nonneg(const IDual& a) {
  const Interval s = sqrt_nonneg(a.v);
  const Interval k = Interval(0.5) / s;
  return {s, a.dx * k, a.dy * k};
}

}  // namespace catoptric
