#include "contour/chain_bounds.hpp"

#include <algorithm>

namespace catoptric {

namespace {

Interval value(const Interval& a) { return a; }
Interval value(const Affine& a) { return a.range(); }
void restrict_value(Interval& a, Interval to) { a = meet(a, to); }
// An affine form cannot be restricted without losing its correlation; it stays valid (it
// encloses the value for every ray that hits, and more).
void restrict_value(Affine&, Interval) {}

template <class N>
N norm2(const V3<N>& a) {
  return square(a.x) + square(a.y) + square(a.z);
}

// One reflection of the bundle on sphere (c, R), for the rays that hit it (docs/region-culling.md,
// "a reflection step"). With oc = c - o, b = oc . d, q = oc - b d (the centre's offset from the
// ray's line, |q|^2 = p2) and s = sqrt(R^2 - p2), a ray that hits meets the sphere at
// o + (b - s) d and leaves along d (2 p2 / R^2 - 1) - (2 s / R^2) q (the law of reflection with
// the normal -(q + s d) / R). A ray hits iff b > 0, p2 < R^2 and |oc| > R, so on the rays that
// hit, b and p2 lie in their intervals restricted to those conditions.
template <class N>
void reflect_bundle(Bundle<N>& rb, const Vec3& centre, double radius) {
  const double r2 = radius * radius;
  const V3<N> oc = lift<N>(centre) - rb.origin;
  N b = dot3(oc, rb.dir);
  const V3<N> q = oc - b * rb.dir;
  N p2 = norm2(q);
  const N oc2 = norm2(oc);
  const Interval bv = value(b), pv = value(p2), ov = value(oc2);
  if (bv.hi <= 0 || pv.lo >= r2 || ov.hi <= r2) {
    rb.exists = rb.everywhere = false;
    return;
  }
  if (!(bv.lo > 0 && pv.hi < r2 && ov.lo > r2)) rb.everywhere = false;
  restrict_value(b, {0.0, HUGE_VAL});
  restrict_value(p2, {-HUGE_VAL, r2});
  const N s = sqrt_nonneg(N(r2) - p2);
  N t = b - s;
  restrict_value(t, {0.0, HUGE_VAL});
  const V3<N> hit = rb.origin + t * rb.dir;
  const N inv_r2 = N(1.0) / N(r2);
  const V3<N> dir = ((N(2.0) * p2) * inv_r2 - N(1.0)) * rb.dir - ((N(2.0) * s) * inv_r2) * q;
  rb.origin = hit;
  rb.dir = dir;
  // Every component of a unit vector lies in [-1, 1].
  restrict_value(rb.dir.x, {-1, 1});
  restrict_value(rb.dir.y, {-1, 1});
  restrict_value(rb.dir.z, {-1, 1});
}

// Natural enclosure of gap_X from a bundle: the distance to the half-line is at least the
// distance to the line, |q|, and it is |oc| where the centre lies behind the origin (b <= 0);
// at most max(|q|, |oc|).
Interval natural_gap(const RayBundle& rb, const Sphere& s) {
  const V3<Interval> oc = lift<Interval>(s.center) - rb.origin;
  const Interval b = dot3(oc, rb.dir);
  const V3<Interval> q = oc - b * rb.dir;
  const Interval line2 = norm2(q), oc2 = norm2(oc);
  const double lower2 = b.hi <= 0 ? std::max(line2.lo, oc2.lo) : line2.lo;
  const double upper2 = b.lo > 0 ? line2.hi : std::max(line2.hi, oc2.hi);
  return sqrt_nonneg(Interval(lower2, upper2)) - Interval(s.radius);
}

}  // namespace

ChainBounds::ChainBounds(const Scene& scene, const Camera& camera, std::vector<int> chain)
    : scene_(scene), camera_(camera), chain_(std::move(chain)) {}

template <class N>
Bundle<N> ChainBounds::evaluate(const N& x, const N& y) const {
  Bundle<N> rb;
  const V3<N> f = lift<N>(camera_.forward()), r = lift<N>(camera_.right()), u = lift<N>(camera_.up());
  if (camera_.projection() == Projection::kPerspective) {
    rb.origin = lift<N>(camera_.eye());
    // f, r, u are orthonormal, so |f + x r + y u|^2 = 1 + x^2 + y^2 exactly.
    const N inv_len = N(1.0) / sqrt_nonneg(N(1.0) + square(x) + square(y));
    rb.dir = inv_len * (f + x * r + y * u);
    restrict_value(rb.dir.x, {-1, 1});
    restrict_value(rb.dir.y, {-1, 1});
    restrict_value(rb.dir.z, {-1, 1});
  } else {
    rb.origin = lift<N>(camera_.eye()) + x * r + y * u;
    rb.dir = f;
  }
  // The eye ray meets Sn first, S0 last.
  for (auto it = chain_.rbegin(); it != chain_.rend() && rb.exists; ++it) {
    const Sphere& s = scene_.spheres[*it];
    reflect_bundle(rb, s.center, s.radius);
  }
  return rb;
}

RayBundle ChainBounds::bundle(double x0, double y0, double x1, double y1) const {
  return evaluate<Interval>(Interval(x0, x1), Interval(y0, y1));
}

CellBundle ChainBounds::cell(double x0, double y0, double x1, double y1) const {
  CellBundle c;
  c.affine = evaluate<Affine>(Affine::coordinate(x0, x1, 0), Affine::coordinate(y0, y1, 1));
  c.hx = 0.5 * (x1 - x0), c.hy = 0.5 * (y1 - y0);
  return c;
}

Interval ChainBounds::gap(const RayBundle& rb, int sphere) const {
  return natural_gap(rb, scene_.spheres[sphere]);
}

ChainBounds::GapBounds ChainBounds::gap(const CellBundle& c, int sphere) const {
  const Sphere& s = scene_.spheres[sphere];
  const Bundle<Affine>& rb = c.affine;
  GapBounds out;
  const V3<Affine> oc = lift<Affine>(s.center) - rb.origin;
  const Affine b = dot3(oc, rb.dir);
  const Interval bv = b.range();
  const V3<Affine> q = oc - b * rb.dir;
  const Affine line2 = norm2(q), oc2 = norm2(oc);
  // As natural_gap, on the ranges; and where every ray has the centre ahead (b > 0), the
  // distance is |q| as one affine form, whose remainder bounds the strip.
  Affine dist;
  if (bv.lo > 0) {
    dist = sqrt_nonneg(line2);
  } else if (bv.hi <= 0) {
    dist = sqrt_nonneg(oc2);
  } else {
    const Interval l = line2.range();
    out.value = sqrt_nonneg(Interval(l.lo, std::max(l.hi, oc2.range().hi))) - Interval(s.radius);
    return out;
  }
  const Affine g = dist - Affine(s.radius);
  out.value = g.range();
  if (rb.everywhere && c.hx > 0 && c.hy > 0) {
    const double gx = g.a / c.hx, gy = g.b / c.hy;
    const double slope = std::sqrt(gx * gx + gy * gy);
    if (slope > 0) out.strip = g.r / slope, out.form = g;
  }
  return out;
}

BundleCone ChainBounds::cone(const CellBundle& c) const {
  BundleCone out;
  const Bundle<Affine>& rb = c.affine;
  const Interval ox = rb.origin.x.range(), oy = rb.origin.y.range(), oz = rb.origin.z.range();
  const Interval dx = rb.dir.x.range(), dy = rb.dir.y.range(), dz = rb.dir.z.range();
  using interval_detail::up;
  out.apex = {ox.mid(), oy.mid(), oz.mid()};
  // Half-diagonals of the boxes; the apex and direction centres are taken as exact, and the
  // boxes' half-widths are measured from them (rounded up).
  auto half = [](const Interval& i, double m) { return up(std::max(i.hi - m, m - i.lo)); };
  const double hx = half(ox, out.apex.x), hy = half(oy, out.apex.y), hz = half(oz, out.apex.z);
  out.apex_radius = up(std::sqrt(up(hx * hx + hy * hy + hz * hz)));
  const Vec3 dc{dx.mid(), dy.mid(), dz.mid()};
  const double ex = half(dx, dc.x), ey = half(dy, dc.y), ez = half(dz, dc.z);
  const double eps = up(std::sqrt(up(ex * ex + ey * ey + ez * ez)));
  const double m = std::sqrt(dc.x * dc.x + dc.y * dc.y + dc.z * dc.z);
  // Every direction d lies in the ball of radius eps about dc; if the ball misses the origin,
  // the angle between d and dc is at most asin(eps / m).
  if (!(m > 0) || !(eps < m * (1 - 1e-9))) return out;
  out.axis = dc / m;
  out.sin_spread = std::min(1.0, eps / m * (1 + 1e-12));
  out.cos_spread = std::sqrt(std::max(0.0, 1 - out.sin_spread * out.sin_spread)) - 1e-12;
  out.bounded = true;
  return out;
}

bool ChainBounds::may_reach(const BundleCone& k, int sphere) const {
  if (!k.bounded) return true;
  const Sphere& s = scene_.spheres[sphere];
  const Vec3 u = s.center - k.apex;
  const double L = std::sqrt(dot(u, u));
  const double rho = (s.radius + k.apex_radius) * (1 + 1e-12);
  if (!(L > rho)) return true;
  // A ray from within apex_radius of the apex passes within r of c only if the ray from the
  // apex parallel to it passes within rho = r + apex_radius, which needs its angle to u to be
  // at most beta = asin(rho / L). Its angle to the axis is at most the spread, so the angle
  // between u and the axis is at most spread + beta; cull when it is larger (cosines, with
  // margins far above the rounding of these few operations).
  const double sin_b = rho / L, cos_b = std::sqrt(std::max(0.0, 1 - sin_b * sin_b));
  const double cos_sum = k.cos_spread * cos_b - k.sin_spread * sin_b;
  const double cos_u = dot(u, k.axis) / L;
  return !(cos_u < cos_sum - 1e-9);
}

}  // namespace catoptric
