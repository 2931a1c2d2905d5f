#include "contour/extended_chain.hpp"

#include <cmath>
#include <stdexcept>

#include "core/dual.hpp"

namespace catoptric {

namespace {

// The extended chain at (x, y): origin and unit direction of the ray leaving S0. `miss`, if
// given, receives for each sphere of the chain (in the order the ray meets them) how far the
// ray passes outside it: distance(half-line, centre) - radius, negative where it hits.
template <class T>
bool trace_chain(const Camera& cam, const Scene& scene, const std::vector<int>& chain, const T& x,
                 const T& y, V3<T>& o, V3<T>& d, T* miss = nullptr) {
  using V = V3<T>;
  const V f = lift<T>(cam.forward()), r = lift<T>(cam.right()), u = lift<T>(cam.up());
  if (cam.projection() == Projection::kPerspective) {
    o = lift<T>(cam.eye());
    const V dd = f + x * r + y * u;
    d = (T(1.0) / sqrt(dot3(dd, dd))) * dd;
  } else {
    o = lift<T>(cam.eye()) + x * r + y * u;
    d = f;
  }
  bool exists = true;
  int k = 0;
  for (auto it = chain.rbegin(); it != chain.rend(); ++it, ++k) {
    const Sphere& s = scene.spheres[*it];
    const V oc = lift<T>(s.center) - o;
    const T b = dot3(oc, d);
    const V q = oc - b * d;
    const T p2 = dot3(q, q);
    const double r2 = s.radius * s.radius;
    if (miss) miss[k] = (value_of(b) > 0 ? sqrt(p2) : sqrt(dot3(oc, oc))) - T(s.radius);
    if (value_of(b) > 0 && value_of(p2) < r2 && value_of(dot3(oc, oc)) > r2) {
      // Hit at o + (b - s) d; normal -(q + s d) / R; d' = d (2 p2 / R^2 - 1) - (2 s / R^2) q.
      const T sq = sqrt(T(r2) - p2);
      o = o + (b - sq) * d;
      // |d'| = 1 exactly when |d| = 1 (|d'|^2 = (2 p2 / R^2 - 1)^2 + 4 p2 (R^2 - p2) / R^4, as
      // q is normal to d), so d' is not normalised again: a sqrt and a division less on each
      // reflection's critical path, and rounding grows |d| by about 1e-16 a reflection.
      d = (T(2.0) * p2 / T(r2) - T(1.0)) * d - (T(2.0) * sq / T(r2)) * q;
    } else {
      exists = false;
      if (value_of(b) > 0) o = o + b * d;  // on to the point of closest approach
    }
  }
  return exists;
}

template <class T>
T halfline_gap(const V3<T>& o, const V3<T>& d, const Sphere& s) {
  const V3<T> oc = lift<T>(s.center) - o;
  const T oc2 = dot3(oc, oc);
  // A ray that starts inside a sphere does not see it (an orthographic eye plane cutting it).
  if (value_of(oc2) <= s.radius * s.radius) return T(s.radius) - sqrt(oc2);
  const T b = dot3(oc, d);
  if (value_of(b) <= 0) return sqrt(oc2) - T(s.radius);
  const V3<T> q = oc - b * d;
  return sqrt(dot3(q, q)) - T(s.radius);
}

}  // namespace

ExtendedChain::ExtendedChain(const Scene& scene, const Camera& camera, std::vector<int> chain)
    : scene_(scene), camera_(camera), chain_(std::move(chain)) {
  // outline() keeps one miss term per sphere of the chain on the stack.
  if (chain_.size() > size_t(kMaxChain))
    throw std::length_error("ExtendedChain: chain longer than kMaxChain");
}

Ray ExtendedChain::ray(Vec2 p, bool* exists) const {
  V3<double> o, d;
  const bool e = trace_chain<double>(camera_, scene_, chain_, p.x, p.y, o, d);
  if (exists) *exists = e;
  return {{o.x, o.y, o.z}, {d.x, d.y, d.z}};
}

double ExtendedChain::gap(const Ray& ray, int sphere) const {
  const V3<double> o{ray.origin.x, ray.origin.y, ray.origin.z}, d{ray.dir.x, ray.dir.y, ray.dir.z};
  return halfline_gap<double>(o, d, scene_.spheres[sphere]);
}

double ExtendedChain::outline(Vec2 p, int sphere, Vec2& gradient, int* active) const {
  V3<Dual2> o, d;
  Dual2 miss[kMaxChain];
  const size_t n = chain_.size();
  trace_chain<Dual2>(camera_, scene_, chain_, Dual2(p.x, 1, 0), Dual2(p.y, 0, 1), o, d, miss);
  const Dual2 g = halfline_gap<Dual2>(o, d, scene_.spheres[sphere]);
  double value = g.v;
  gradient = {g.dx, g.dy};
  // In image-plane units, as the misses below: the gap is a world distance, and a max of terms
  // in two units moved the corners between them with the scene's scale (docs/stability.md,
  // "Scale"). The zero set and the Newton step -f grad f / |grad f|^2 are the same either way.
  const double lg = length(gradient);
  if (lg > 0 && std::isfinite(lg)) value /= lg, gradient /= lg;
  if (active) *active = -1;
  for (size_t k = 0; k < n; ++k) {
    const Vec2 mg{miss[k].dx, miss[k].dy};
    const double l = length(mg);
    if (!(l > 0) || !std::isfinite(l)) continue;
    const double outside = miss[k].v / l;  // about the image-plane distance past the outline
    if (outside > value) {
      value = outside, gradient = mg / l;
      if (active) *active = int(k);
    }
  }
  return value;
}

double ExtendedChain::outline_sign(Vec2 p, int sphere) const {
  // outline() is the largest of gap_X and each miss over its gradient's length. Where every
  // miss is negative (the chain exists), that largest term is negative exactly where gap_X is;
  // the gap and the misses are Dual2's values bit for bit.
  V3<Dual0> o, d;
  Dual0 miss[kMaxChain];
  trace_chain<Dual0>(camera_, scene_, chain_, Dual0(p.x), Dual0(p.y), o, d, miss);
  for (size_t k = 0; k < chain_.size(); ++k)
    if (!(miss[k].v < 0)) {
      Vec2 g;
      return outline(p, sphere, g);
    }
  return halfline_gap<Dual0>(o, d, scene_.spheres[sphere]).v;
}

double ExtendedChain::gap(Vec2 p, int sphere, Vec2& gradient) const {
  V3<Dual2> o, d;
  trace_chain<Dual2>(camera_, scene_, chain_, Dual2(p.x, 1, 0), Dual2(p.y, 0, 1), o, d);
  const Dual2 g = halfline_gap<Dual2>(o, d, scene_.spheres[sphere]);
  gradient = {g.dx, g.dy};
  return g.v;
}

}  // namespace catoptric
