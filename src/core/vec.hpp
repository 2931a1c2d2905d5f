// Vector types used by the geometric core. GLM is the implementation; code outside
// the core (drivers, file formats) uses the plain Point2/Rgb types of forest/ instead.
#pragma once

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace catoptric {

using Vec3 = glm::dvec3;
using Vec2 = glm::dvec2;

using glm::cross;
using glm::dot;
using glm::length;
using glm::normalize;

inline double length2(const Vec3& v) { return dot(v, v); }

// Mirror direction of d about the unit normal n: d' = d - 2 (d.n) n (the spec's law of reflection).
inline Vec3 reflect_dir(const Vec3& d, const Vec3& n) { return d - 2.0 * dot(d, n) * n; }

// What the edge a -> b adds to the winding number of its loop about p: +1 where it crosses p's
// row upwards with p on its left, -1 downwards with p on its right, else 0 (half-open in y, so
// a vertex on the row counts once).
inline int winding_crossing(Vec2 a, Vec2 b, Vec2 p) {
  const double side = (b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y);
  if (a.y <= p.y && b.y > p.y && side > 0) return 1;
  if (a.y > p.y && b.y <= p.y && side < 0) return -1;
  return 0;
}

}  // namespace catoptric
