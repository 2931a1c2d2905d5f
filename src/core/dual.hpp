// Forward-mode derivatives in two variables: a value with its gradient in (x, y). The ray
// chain is evaluated once with doubles (membership) and once with Dual2 (gradients for Newton
// steps and Lipschitz bounds); the same template code gives both, so they cannot disagree.
#pragma once

#include <cmath>

#include "core/vec.hpp"

namespace catoptric {

struct Dual2 {
  double v = 0, dx = 0, dy = 0;
  Dual2() = default;
  Dual2(double value) : v(value) {}  // NOLINT: constants promote implicitly
  Dual2(double value, double gx, double gy) : v(value), dx(gx), dy(gy) {}
};

inline Dual2 operator+(Dual2 a, Dual2 b) {
  return {a.v + b.v, a.dx + b.dx, a.dy + b.dy};
}
inline Dual2 operator-(Dual2 a, Dual2 b) {
  return {a.v - b.v, a.dx - b.dx, a.dy - b.dy};
}
inline Dual2 operator-(Dual2 a) {
  return {-a.v, -a.dx, -a.dy};
}
inline Dual2 operator*(Dual2 a, Dual2 b) {
  return {a.v * b.v, a.dx * b.v + a.v * b.dx, a.dy * b.v + a.v * b.dy};
}
inline Dual2 operator/(Dual2 a, Dual2 b) {
  const double inv = 1.0 / b.v, q = a.v * inv;
  return {q, (a.dx - q * b.dx) * inv, (a.dy - q * b.dy) * inv};
}
inline Dual2 sqrt(Dual2 a) {
  const double s = std::sqrt(a.v), k = s > 0 ? 0.5 / s : 0.0;
  return {s, a.dx * k, a.dy * k};
}
// Dual2's value part alone, rounded operation for operation as Dual2 rounds it (its quotient is
// a product with the reciprocal): the same code on Dual0 gives bit for bit Dual2's values at a
// third of the cost, where only a value's sign is asked (the contour tracer's bisections).
struct Dual0 {
  double v = 0;
  Dual0() = default;
  Dual0(double value) : v(value) {}  // NOLINT: constants promote implicitly
};
inline Dual0 operator+(Dual0 a, Dual0 b) { return {a.v + b.v}; }
inline Dual0 operator-(Dual0 a, Dual0 b) { return {a.v - b.v}; }
inline Dual0 operator-(Dual0 a) { return {-a.v}; }
inline Dual0 operator*(Dual0 a, Dual0 b) { return {a.v * b.v}; }
inline Dual0 operator/(Dual0 a, Dual0 b) { return {a.v * (1.0 / b.v)}; }
inline Dual0 sqrt(Dual0 a) { return {std::sqrt(a.v)}; }
inline double value_of(const Dual0& a) { return a.v; }

inline double sqrt(double a) {
  return std::sqrt(a);
}  // so templates find both
inline double value_of(double a) {
  return a;
}
inline double value_of(const Dual2& a) {
  return a.v;
}

// A 3-vector over double, Dual2, or the interval and affine types (core/interval.hpp, affine.hpp).
// Its few operations are forced inline: the ray chain's inner loop calls them (GCC left dot3 out
// of line, 5-7% of a build).
template <class T>
struct V3 {
  T x, y, z;
};
template <class T>
[[gnu::always_inline]] inline V3<T> operator+(const V3<T>& a, const V3<T>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
[[gnu::always_inline]] inline V3<T> operator-(const V3<T>& a, const V3<T>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
[[gnu::always_inline]] inline V3<T> operator*(const T& s, const V3<T>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <class T>
[[gnu::always_inline]] inline T dot3(const V3<T>& a, const V3<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
// A double vector as a V3 of constants (of Dual2, or of an interval or affine type).
template <class T>
[[gnu::always_inline]] inline V3<T> lift(const Vec3& v) {
  return {T(v.x), T(v.y), T(v.z)};
}

}  // namespace catoptric
