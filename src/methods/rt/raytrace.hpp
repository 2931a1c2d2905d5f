// Method `rt`: the thesis's Whitted-style mirror ray tracer (its section 2.2.2) with the spec's
// shading models. The reference every other method is checked against.
#pragma once

#include <vector>

#include "scene/sphere_bvh.hpp"
#include "scene/camera.hpp"
#include "scene/scene.hpp"

namespace catoptric {

// One hit of a ray chain: which sphere, where, at which level (0 = eye ray).
struct ChainHit {
  int sphere;
  Vec3 point;
  Vec3 normal;
};

class RayTracer {
 public:
  // max_depth < 0 takes the scene's max_depth.
  RayTracer(const Scene& scene, int max_depth = -1);

  const Scene& scene() const { return scene_; }
  const Camera& camera() const { return camera_; }
  int max_depth() const { return max_depth_; }

  // Colour of the ray (level 0 when it is an eye ray). If `rays` is given, the number of rays
  // cast (eye ray plus mirror rays) is added to it; if `path` is given, it is set to the spheres
  // the ray hits, nearest first. `from`: the sphere the ray leaves (a mirror ray), not hit first.
  Rgb trace(const Ray& ray, long* rays = nullptr, std::vector<int>* path = nullptr, int from = -1) const;
  // Colour seen at image-plane point (x, y).
  Rgb shade_point(double x, double y) const { return trace(camera_.eye_ray(x, y)); }
  // The chain of spheres the eye ray through (x, y) visits, nearest first, up to max_depth + 1
  // hits; `hits` is cleared first. Stops early at a sphere with zero reflectance.
  void chain(double x, double y, std::vector<ChainHit>& hits) const;

  const SphereBvh& bvh() const { return bvh_; }

 private:
  const Scene& scene_;
  Camera camera_;
  SphereBvh bvh_;
  int max_depth_;
};

}  // namespace catoptric
