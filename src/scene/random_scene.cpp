#include "scene/random_scene.hpp"

#include <cmath>
#include <random>
#include <string>

namespace catoptric {

Scene random_scene(uint64_t random_seed, const RandomSceneOptions& opt) {
  std::mt19937_64 rng(random_seed);
  std::uniform_real_distribution<double> u(0, 1);
  Scene s;
  s.width = opt.width;
  s.height = opt.height;
  s.max_depth = opt.max_depth;
  s.background = {0.1 * u(rng), 0.1 * u(rng), 0.15 * u(rng)};
  // Spheres in a cube of side ~ n^(1/3) * 2.5, radii 0.4 .. 1.
  const double side = 2.5 * std::cbrt(double(opt.spheres));
  for (int tries = 0; int(s.spheres.size()) < opt.spheres && tries < 10000; ++tries) {
    Sphere sp;
    sp.radius = 0.4 + 0.6 * u(rng);
    sp.center = Vec3((u(rng) - 0.5) * side, (u(rng) - 0.5) * side, (u(rng) - 0.5) * side);
    bool ok = true;
    for (const Sphere& o : s.spheres)
      ok = ok && length(o.center - sp.center) > (o.radius + sp.radius) * (1 + opt.min_gap);
    if (!ok) continue;
    sp.name = "S" + std::to_string(s.spheres.size());
    sp.color = {0.1 + 0.6 * u(rng), 0.1 + 0.6 * u(rng), 0.1 + 0.6 * u(rng)};
    sp.reflectance = 0.3 + 0.6 * u(rng);
    s.spheres.push_back(sp);
  }
  // Camera on a random direction, far enough that the cube fits the 40-degree view.
  const double th = 2 * std::acos(-1.0) * u(rng), z = 0.6 * (2 * u(rng) - 1);
  const Vec3 dir(std::sqrt(1 - z * z) * std::cos(th), z, std::sqrt(1 - z * z) * std::sin(th));
  s.camera.look_at = Vec3(0.0);
  s.camera.eye = dir * (side * 2.2);
  s.camera.up = {0, 1, 0};
  if (opt.orthographic) {
    s.camera.projection = Projection::kOrthographic;
    s.camera.height = side * 1.6;
  }
  return s;
}

}  // namespace catoptric
