#include "region/chain_shading.hpp"

#include "core/ray.hpp"
#include "scene/shading.hpp"

namespace catoptric {

bool chain_colour(const Scene& scene, const Camera& cam, const std::vector<int>& string,
                  int max_depth, double x, double y, ChainColour& out, Ray* mirror) {
  Ray ray = cam.eye_ray(x, y);
  double weight = 1;
  Rgb total(0.0), last(0.0);
  const int level = int(string.size()) - 1;
  for (int k = level; k >= 0; --k) {
    const Sphere& s = scene.spheres[string[k]];
    const double t = ray_sphere_front(ray, s.center, s.radius);
    if (t == kNoHit) return false;
    const Vec3 p = ray.origin + t * ray.dir;
    const auto [n, m] = mirror_bounce(ray.dir, p, s.center, s.radius);
    last = weight * surface_term(scene, s, n, m);
    total += last;
    if (k > 0) weight *= s.reflectance;
    ray = {p, m};
  }
  if (mirror) *mirror = ray;
  const Sphere& s0 = scene.spheres[string[0]];
  out.own = last;
  out.escape = level < max_depth ? weight * s0.reflectance * scene.background : Rgb(0.0);
  out.total = total + out.escape;
  return true;
}

}  // namespace catoptric
