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

}  // namespace catoptric
