// The stability family of issue 12 (docs/stability.md): zoomed views of ordinary scenes, aimed at
// random points on sphere outlines, on reflection contours and inside spheres, with fields of
// view from 0.2 to 5 degrees (orthographic: heights from 1e-3 to 3e-2 of the scene's), and
// tight clusters of mirrors with gaps of 1% to 5% of their radius at depth 8. Each case is a
// scene of its own; the tests render it with every region method and with rt --spp 16.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "core/ray.hpp"
#include "methods/rt/raytrace.hpp"
#include "scene/camera.hpp"
#include "scene/random_scene.hpp"
#include "scene/scene.hpp"

namespace catoptric::test {

struct FamilyCase {
  std::string name;
  Scene scene;
};

// The string of spheres the eye ray through (x, y) visits (nearest first), as sphere indices.
inline std::vector<int> visited_string(const RayTracer& rt, Vec2 p) {
  std::vector<ChainHit> hits;
  rt.chain(p.x, p.y, hits);
  std::vector<int> s;
  for (const ChainHit& h : hits) s.push_back(h.sphere);
  return s;
}

// A point where the visited string changes, between a and b (their strings differ), to 1e-12
// of the image height.
inline Vec2 boundary_between(const RayTracer& rt, Vec2 a, Vec2 b, double scale) {
  const std::vector<int> sa = visited_string(rt, a);
  for (int i = 0; i < 80 && length(b - a) > 1e-12 * scale; ++i) {
    const Vec2 m = 0.5 * (a + b);
    (visited_string(rt, m) == sa ? a : b) = m;
  }
  return 0.5 * (a + b);
}

// The base scene looked at through a narrow window centred on image point c of its camera.
inline Scene zoomed(const Scene& base, Vec2 c, double zoom, int size) {
  const Camera cam(base);
  Scene s = base;
  s.width = s.height = size;
  if (cam.projection() == Projection::kOrthographic) {
    s.camera.eye = cam.eye() + c.x * cam.right() + c.y * cam.up();
    s.camera.look_at = s.camera.eye + cam.forward();
    s.camera.up = cam.up();
    s.camera.height = base.camera.height * zoom;
  } else {
    const Ray r = cam.eye_ray(c.x, c.y);
    s.camera.look_at = r.origin + r.dir;
    s.camera.up = cam.up();
    s.camera.fov_deg = std::max(1e-3, base.camera.fov_deg * zoom);
  }
  return s;
}

// `count` zoomed views over the given base scenes, reproducible from `random_seed`.
inline std::vector<FamilyCase> zoom_family(const std::vector<FamilyCase>& bases, int count, uint64_t random_seed,
                                           int size) {
  std::mt19937_64 rng(random_seed);
  std::uniform_real_distribution<double> u01(0, 1);
  std::vector<FamilyCase> out;
  for (int k = 0; out.size() < size_t(count) && k < 50 * count; ++k) {
    const FamilyCase& base = bases[size_t(k) % bases.size()];
    const Scene& scene = base.scene;
    const Camera cam(scene);
    const RayTracer rt(scene);
    const double w = cam.half_width(), h = cam.half_height();
    const int kind = k % 3;  // 0 outline, 1 reflection contour, 2 inside a sphere
    const Vec2 p{(2 * u01(rng) - 1) * w, (2 * u01(rng) - 1) * h};
    const double angle = 2 * std::acos(-1.0) * u01(rng);
    const Vec2 dir{std::cos(angle), std::sin(angle)};
    const std::vector<int> sp = visited_string(rt, p);
    Vec2 target = p;
    std::string what = "inside";
    if (kind == 2) {
      if (sp.empty()) continue;
    } else {
      // Walk from p along dir until the visited string changes in the way the kind wants.
      bool found = false;
      Vec2 a = p;
      std::vector<int> sa = sp;
      for (int step = 1; step <= 200 && !found; ++step) {
        const Vec2 b = p + (step * 0.01 * h) * dir;
        if (std::fabs(b.x) > w || std::fabs(b.y) > h) break;
        const std::vector<int> sb = visited_string(rt, b);
        const bool outline = sa.empty() != sb.empty() || (!sa.empty() && !sb.empty() && sa[0] != sb[0]);
        const bool contour = !outline && sa != sb;
        if ((kind == 0 && outline) || (kind == 1 && contour)) {
          target = boundary_between(rt, a, b, h);
          found = true;
        }
        a = b, sa = sb;
      }
      if (!found) continue;
      what = kind == 0 ? "outline" : "contour";
    }
    // Fields of view 0.2 .. 5 degrees (log-uniform); orthographic heights in proportion.
    const double fov = std::exp(std::log(0.2) + (std::log(5.0) - std::log(0.2)) * u01(rng));
    const double zoom = fov / 40.0;
    char name[160];
    std::snprintf(name, sizeof name, "%s, %s at (%.4f, %.4f), zoom %.2g", base.name.c_str(), what.c_str(),
                  target.x, target.y, zoom);
    out.push_back({name, zoomed(scene, target, zoom, size)});
  }
  return out;
}

// Four mirrors of radius 1 in a tetrahedron-like cluster with the given gap between neighbours,
// seen from a random direction, at depth 8.
inline Scene tight_cluster(double gap, uint64_t random_seed, int size) {
  std::mt19937_64 rng(random_seed);
  std::uniform_real_distribution<double> u01(0, 1);
  Scene s;
  s.width = s.height = size;
  s.max_depth = 8;
  s.background = {0.15, 0.2, 0.3};
  const double d = 2 + gap;  // centre distance
  const Vec3 c[4] = {{0, 0, 0}, {d, 0, 0}, {d / 2, d * std::sqrt(3.0) / 2, 0},
                     {d / 2, d * std::sqrt(3.0) / 6, d * std::sqrt(2.0 / 3.0)}};
  const Rgb colours[4] = {{0.5, 0.1, 0.1}, {0.1, 0.45, 0.1}, {0.1, 0.1, 0.5}, {0.45, 0.4, 0.1}};
  for (int i = 0; i < 4; ++i)
    s.spheres.push_back(make_sphere("M" + std::to_string(i), c[i], 1, colours[i], 0.75 + 0.1 * u01(rng)));
  const Vec3 centre = 0.25 * (c[0] + c[1] + c[2] + c[3]);
  const double th = std::acos(2 * u01(rng) - 1), ph = 2 * std::acos(-1.0) * u01(rng);
  const Vec3 view{std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)};
  s.camera.eye = centre + 9.0 * view;
  s.camera.look_at = centre;
  s.camera.up = std::fabs(view.y) < 0.9 ? Vec3(0, 1, 0) : Vec3(1, 0, 0);
  s.camera.fov_deg = 36;
  return s;
}

}  // namespace catoptric::test
