// One-dimensional root finding for the reflection primitives: bracketed roots of continuous
// functions (TOMS 748, Alefeld-Potra-Shi, through Boost.Math) and the real roots of a
// polynomial of degree <= 4 in an interval, isolated between the roots of its derivatives.
#pragma once

#include <boost/math/policies/policy.hpp>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <utility>

namespace catoptric::roots {

// The root of f in [a, b] given f(a) and f(b) of opposite signs (or one of them zero), to
// full double precision. Never throws: a bracket without a sign change returns the end with
// the smaller |f|.
template <class F>
double bracketed(const F& f, double a, double b, double fa, double fb) {
  if (fa == 0) return a;
  if (fb == 0) return b;
  if ((fa < 0) == (fb < 0)) return std::fabs(fa) < std::fabs(fb) ? a : b;
  if (a > b) {  // TOMS 748 wants a < b
    std::swap(a, b);
    std::swap(fa, fb);
  }
  using namespace boost::math::policies;
  using NoThrow = policy<evaluation_error<ignore_error>, domain_error<ignore_error>>;
  std::uintmax_t iterations = 200;
  const auto r = boost::math::tools::toms748_solve(
      f, a, b, fa, fb, boost::math::tools::eps_tolerance<double>(53), iterations, NoThrow());
  const double lo = r.first, hi = r.second;
  const double flo = f(lo), fhi = f(hi);
  return std::fabs(flo) <= std::fabs(fhi) ? lo : hi;
}
template <class F>
double bracketed(const F& f, double a, double b) {
  return bracketed(f, a, b, f(a), f(b));
}

// p(x) = c[0] + c[1] x + ... + c[n] x^n by Horner's rule.
inline double poly_eval(const double* c, int n, double x) {
  double v = c[n];
  for (int i = n - 1; i >= 0; --i) v = v * x + c[i];
  return v;
}

// Real roots of the polynomial c[0..n] (n <= 4) in [lo, hi], ascending; returns how many.
// Between consecutive roots of p' the polynomial is monotone, so each sign change there is
// one simple root, found by bracketed(); a critical point where |p| is at rounding level
// (a double root, or two roots closer than double precision separates) counts once.
inline int poly_roots_in(const double* c, int n, double lo, double hi, double* out) {
  while (n > 0 && c[n] == 0.0) --n;
  if (n == 0) return 0;
  if (n == 1) {
    const double x = -c[0] / c[1];
    if (x >= lo && x <= hi) {
      out[0] = x;
      return 1;
    }
    return 0;
  }
  if (n == 2) {  // closed form without cancellation
    const double disc = c[1] * c[1] - 4 * c[2] * c[0];
    if (disc < 0) return 0;
    const double q = -0.5 * (c[1] + std::copysign(std::sqrt(disc), c[1]));
    double r[2] = {q / c[2], q != 0 ? c[0] / q : q / c[2]};
    if (r[0] > r[1]) std::swap(r[0], r[1]);
    int k = 0;
    for (int i = 0; i < 2; ++i)
      if (r[i] >= lo && r[i] <= hi && (k == 0 || out[k - 1] != r[i])) out[k++] = r[i];
    return k;
  }
  double d[4];
  for (int i = 1; i <= n; ++i) d[i - 1] = i * c[i];
  double crit[6];
  int m = 0;
  crit[m++] = lo;
  double dr[4];
  const int nd = poly_roots_in(d, n - 1, lo, hi, dr);
  for (int i = 0; i < nd; ++i) crit[m++] = dr[i];
  crit[m++] = hi;
  double scale = 0;  // size of the terms of p on the interval, for the rounding level
  const double xm = std::fmax(std::fabs(lo), std::fabs(hi));
  for (int i = 0; i <= n; ++i) scale += std::fabs(c[i]) * std::pow(xm, i);
  const double tiny = 16 * 2.2e-16 * scale;
  const auto p = [&](double x) { return poly_eval(c, n, x); };
  int k = 0;
  for (int i = 0; i + 1 < m; ++i) {
    const double a = crit[i], b = crit[i + 1];
    const double pa = p(a), pb = p(b);
    // A root at a critical point (touching zero without a sign change).
    if (i > 0 && std::fabs(pa) <= tiny && (k == 0 || out[k - 1] != a)) {
      const double pl = p(crit[i - 1]);
      if ((pl < 0) == (pb < 0)) out[k++] = a;
    }
    if (pa != 0 && pb != 0 && (pa < 0) != (pb < 0)) {
      const double x = bracketed(p, a, b, pa, pb);
      if (k == 0 || out[k - 1] != x) out[k++] = x;
    } else if (pa == 0 && (k == 0 || out[k - 1] != a)) {
      out[k++] = a;
    } else if (i + 2 == m && pb == 0 && (k == 0 || out[k - 1] != b)) {
      out[k++] = b;
    }
  }
  return k;
}

}  // namespace catoptric::roots
