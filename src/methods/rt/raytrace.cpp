#include "methods/rt/raytrace.hpp"

#include "scene/shading.hpp"

namespace catoptric {

RayTracer::RayTracer(const Scene& scene, int max_depth)
    : scene_(scene),
      camera_(scene),
      bvh_(scene.spheres),
      max_depth_(max_depth < 0 ? scene.max_depth : max_depth) {}

// C = C(O_0) + K_0 (C(O_1) + K_1 (...)), unrolled: `weight` is the product of reflectances.
Rgb RayTracer::trace(const Ray& eye_ray, long* rays, std::vector<int>* path, int from) const {
  if (path) path->clear();
  Ray ray = eye_ray;
  Rgb colour(0.0);
  double weight = 1.0;
  for (int level = 0;; ++level) {
    if (rays) ++*rays;
    const Hit hit = bvh_.nearest(ray, from);
    if (hit.sphere < 0) {
      colour += weight * scene_.background;
      break;
    }
    if (path) path->push_back(hit.sphere);
    const Sphere& s = scene_.spheres[hit.sphere];
    const Vec3 p = ray.origin + hit.t * ray.dir;
    const auto [n, m] = mirror_bounce(ray.dir, p, s.center, s.radius);
    colour += weight * surface_term(scene_, s, n, m);
    if (level >= max_depth_ || s.reflectance == 0.0) break;
    weight *= s.reflectance;
    ray = {p, m};
    from = hit.sphere;
  }
  return colour;
}

void RayTracer::chain(double x, double y, std::vector<ChainHit>& hits) const {
  hits.clear();
  Ray ray = camera_.eye_ray(x, y);
  int from = -1;
  for (int level = 0; level <= max_depth_; ++level) {
    const Hit hit = bvh_.nearest(ray, from);
    if (hit.sphere < 0) return;
    const Sphere& s = scene_.spheres[hit.sphere];
    const Vec3 p = ray.origin + hit.t * ray.dir;
    const Bounce b = mirror_bounce(ray.dir, p, s.center, s.radius);
    hits.push_back({hit.sphere, p, b.normal});
    if (s.reflectance == 0.0) return;
    ray = {p, b.dir};
    from = hit.sphere;
  }
}

}  // namespace catoptric
