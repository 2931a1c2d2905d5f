// The in-memory scene: exactly the fields of /work/shared/spec/scene-format.md, validated.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/vec.hpp"

namespace catoptric {

using Rgb = Vec3;  // linear colour, one double per channel

enum class Projection { kPerspective, kOrthographic };
enum class Shading { kFlat, kPhong };

struct CameraSpec {
  Projection projection = Projection::kPerspective;
  Vec3 eye{0, 0, 10};
  Vec3 look_at{0, 0, 0};
  Vec3 up{0, 1, 0};
  double fov_deg = 40.0;  // perspective: full vertical field of view
  double height = 0.0;    // orthographic: world-space image height
};

struct Light {
  Vec3 direction;  // unit, towards the light
  Rgb color{1, 1, 1};
};

struct Sphere {
  std::string name;
  Vec3 center;
  double radius = 1.0;
  Rgb color{0, 0, 0};
  double reflectance = 0.0;  // K
  double diffuse = 1.0;
  double specular = 0.0;
  double shininess = 32.0;
};

// A flat-shaded sphere (scenes built in code: tests, benchmarks).
inline Sphere make_sphere(std::string name, Vec3 center, double radius, Rgb colour, double reflectance) {
  Sphere s;
  s.name = std::move(name);
  s.center = center;
  s.radius = radius;
  s.color = colour;
  s.reflectance = reflectance;
  return s;
}

struct Scene {
  CameraSpec camera;
  int width = 512;
  int height = 512;
  Rgb background{0, 0, 0};
  int max_depth = 3;
  Shading shading = Shading::kFlat;
  double ambient = 0.1;
  std::vector<Light> lights;
  std::vector<Sphere> spheres;

  double aspect() const { return double(width) / double(height); }
  // Index of the sphere with this name, or -1.
  int find_sphere(const std::string& name) const;
};

// Applies a similarity x -> s x to all lengths (eye, look_at, centres, radii, ortho height).
// The picture must not change (tests/render/scale_invariance_test.cpp).
Scene scaled_scene(const Scene& scene, double s);

}  // namespace catoptric
