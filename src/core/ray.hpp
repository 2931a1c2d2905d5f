// Rays and their intersection with spheres, in double precision.
#pragma once

#include <cmath>
#include <limits>

#include "core/vec.hpp"

namespace catoptric {

struct Ray {
  Vec3 origin;
  Vec3 dir;  // unit length
};

inline constexpr double kNoHit = std::numeric_limits<double>::infinity();

// Distance along the ray to the front surface of the sphere, or kNoHit.
//
// Only entry points count: a ray whose origin is inside the sphere does not see it (the
// orthographic near-plane rule, docs/scene-semantics.md). Mirror rays start on the surface of
// their mirror, outside every other sphere, so this needs no epsilon and is scale-invariant.
//
// Numerically stable form (Hearn & Baker; Haines et al., Ray Tracing Gems ch. 7): the
// discriminant is computed from the perpendicular offset of the centre, not from b^2 - c,
// so a grazing ray from far away keeps its precision.
inline double ray_sphere_front(const Ray& ray, const Vec3& center, double radius) {
  const Vec3 oc = center - ray.origin;
  const double b = dot(oc, ray.dir);  // distance to the foot of the perpendicular
  const Vec3 perp = oc - b * ray.dir;
  const double r2 = radius * radius;
  const double disc = r2 - dot(perp, perp);  // half-chord squared
  if (disc < 0.0) return kNoHit;
  const double c = dot(oc, oc) - r2;  // > 0 iff origin is outside
  if (c <= 0.0 || b <= 0.0) return kNoHit;
  // Near root without cancellation: t = c / (b + sqrt(disc)).
  return c / (b + std::sqrt(disc));
}

// A ray of unit direction `d` meeting the sphere (c, r) at p: the unit normal there and the
// mirror direction. A unit vector reflected about a unit normal is unit to within a few ulps,
// so the direction is not normalised again: that sqrt and division per bounce were 7% of the
// CTM's and 10% of `rt --spp 4`'s time on the kaleidoscope at 512 px (docs/ctm.md), and after
// 16 bounces the length is still within about 1e-14 of 1, which changes ray_sphere_front's
// distances by as little.
struct Bounce {
  Vec3 normal, dir;
};
inline Bounce mirror_bounce(const Vec3& d, const Vec3& p, const Vec3& c, double r) {
  const Vec3 n = (p - c) * (1.0 / r);
  return {n, reflect_dir(d, n)};
}

}  // namespace catoptric
