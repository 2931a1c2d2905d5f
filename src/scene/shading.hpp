// The spec's shading models, shared by every method so that they agree to the last bit.
#pragma once

#include <cmath>

#include "scene/scene.hpp"

namespace catoptric {

// The surface's own term at a hit: C(O) for flat; ambient + diffuse + specular for phong.
// `n` is the outward unit normal, `mirror` the unit mirror direction of the incoming ray.
inline Rgb surface_term(const Scene& scene, const Sphere& s, const Vec3& n, const Vec3& mirror) {
  if (scene.shading == Shading::kFlat) return s.color;
  Rgb c = scene.ambient * s.color;
  for (const Light& l : scene.lights) {
    const double nl = std::max(0.0, dot(n, l.direction));
    const double rl = std::max(0.0, dot(mirror, l.direction));
    c += (s.diffuse * nl * s.color + s.specular * std::pow(rl, s.shininess) * Rgb(1.0)) * l.color;
  }
  return c;
}

// An upper bound on any surface term of sphere s, over all normals and mirror directions.
// Used to prune reflections whose largest possible contribution is invisible.
inline Rgb max_surface_term(const Scene& scene, const Sphere& s) {
  if (scene.shading == Shading::kFlat) return s.color;
  Rgb c = scene.ambient * s.color;
  for (const Light& l : scene.lights) c += (s.diffuse * s.color + s.specular * Rgb(1.0)) * l.color;
  return c;
}

}  // namespace catoptric
