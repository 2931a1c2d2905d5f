// The hierarchy must answer exactly as a scan of every sphere does. The scan is written here,
// not taken from SphereBvh: it calls the intersection primitive (core/ray.hpp) on every sphere,
// so the comparison checks the hierarchy's traversal bit for bit; the primitive itself is
// checked against the independent oracle's intersection (tests/oracle/).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include "scene/sphere_bvh.hpp"
#include "oracle/oracle_trace.hpp"
#include "scene/scene_load.hpp"
#include "test_support.hpp"

namespace catoptric {
namespace {

// Nearest front-surface hit by scanning every sphere but `exclude`; ties go to the lower index.
Hit scan(const std::vector<Sphere>& spheres, const Ray& ray, int exclude) {
  Hit best;
  for (int i = 0; i < int(spheres.size()); ++i) {
    if (i == exclude) continue;
    const double t = ray_sphere_front(ray, spheres[size_t(i)].center, spheres[size_t(i)].radius);
    if (t < best.t) best = {i, t};
  }
  return best;
}

// The oracle's nearest hit for the same ray (its own intersection code).
int oracle_nearest(const oracle::Tracer& o, const Ray& ray, int exclude, double& t) {
  return o.nearest({ray.origin, ray.dir}, exclude, t);
}

TEST(SphereBvh, MatchesBruteForceOnTheMolecule) {
  const Scene s = load_scene_file(test::source_path("samples/molecule.json")).scene;
  ASSERT_GT(s.spheres.size(), 30u);
  const SphereBvh bvh(s.spheres);
  const oracle::Tracer independent(oracle::from_engine(s));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  int hits = 0, disagreements = 0;
  for (int k = 0; k < 20000; ++k) {
    Ray ray;
    int exclude = -1;
    if (k % 2 == 0) {  // rays from outside towards the molecule
      ray.origin = Vec3(u(rng) * 20, u(rng) * 20, u(rng) * 20);
      const Vec3 target = s.spheres[k % s.spheres.size()].center + 0.5 * Vec3(u(rng), u(rng), u(rng));
      ray.dir = normalize(target - ray.origin);
    } else {  // mirror-like rays leaving a sphere's surface outwards
      exclude = int(rng() % s.spheres.size());
      const Vec3 n = normalize(Vec3(u(rng), u(rng), u(rng)));
      ray.origin = s.spheres[exclude].center + s.spheres[exclude].radius * n;
      Vec3 d = normalize(Vec3(u(rng), u(rng), u(rng)));
      if (dot(d, n) < 0) d = -d;
      ray.dir = d;
    }
    const Hit a = bvh.nearest(ray, exclude), b = scan(s.spheres, ray, exclude);
    ASSERT_EQ(a.sphere, b.sphere) << "ray " << k;
    if (a.sphere >= 0) {
      EXPECT_EQ(a.t, b.t);
    }
    hits += a.sphere >= 0;
    // The independent intersection finds the same sphere at the same distance (to rounding);
    // it may differ only on a near-tie or a grazing ray, which random rays almost never are.
    double t_oracle;
    const int o = oracle_nearest(independent, ray, exclude, t_oracle);
    if (o != a.sphere)
      ++disagreements;
    else if (o >= 0) {
      EXPECT_NEAR(t_oracle, a.t, 1e-12 * (1 + a.t)) << "ray " << k;
    }
  }
  EXPECT_GT(hits, 5000);
  EXPECT_LT(disagreements, 5);
}

// boxes_met (the region search's crowded leaves use it to skip candidates no sample ray hits):
// every sphere the half-line passes through (it hits the sphere's front at a positive distance,
// or passes within the radius of the centre ahead of an origin outside) is among the boxes met,
// for rays from outside, grazing rays, axis-parallel rays and rays leaving a surface.
TEST(SphereBvh, BoxesMetHoldEverySphereTheHalfLineCrosses) {
  const Scene s = load_scene_file(test::source_path("samples/molecule.json")).scene;
  const SphereBvh bvh(s.spheres);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  size_t crossed = 0, met = 0;
  std::vector<int> boxes;
  for (int k = 0; k < 20000; ++k) {
    Ray ray;
    const Sphere& target = s.spheres[size_t(k) % s.spheres.size()];
    if (k % 3 == 0) {  // towards a sphere, grazing its outline
      ray.origin = Vec3(u(rng) * 20, u(rng) * 20, u(rng) * 20);
      const Vec3 to = target.center - ray.origin, side = normalize(cross(to, Vec3(u(rng), u(rng), u(rng))));
      ray.dir = normalize(to + target.radius * (1 - 1e-9 * std::fabs(u(rng))) * side);
    } else if (k % 3 == 1) {  // axis-parallel through a sphere
      ray.origin = target.center + Vec3(0.9 * target.radius * u(rng), 0.9 * target.radius * u(rng), 30);
      ray.dir = Vec3(0, 0, -1);
      if (k % 2) std::swap(ray.dir.x, ray.dir.z), std::swap(ray.origin.x, ray.origin.z);
    } else {  // leaving a surface
      const Vec3 n = normalize(Vec3(u(rng), u(rng), u(rng)));
      ray.origin = target.center + target.radius * n;
      Vec3 d = normalize(Vec3(u(rng), u(rng), u(rng)));
      if (dot(d, n) < 0) d = -d;
      ray.dir = d;
    }
    boxes.clear();
    bvh.boxes_met(ray, boxes);
    met += boxes.size();
    for (int i = 0; i < int(s.spheres.size()); ++i) {
      const Vec3 oc = s.spheres[size_t(i)].center - ray.origin;
      const double b = dot(oc, ray.dir), r = s.spheres[size_t(i)].radius;
      const Vec3 q = oc - b * ray.dir;
      if (!(dot(oc, oc) > r * r && b > 0 && dot(q, q) < r * r)) continue;
      ++crossed;
      EXPECT_NE(std::find(boxes.begin(), boxes.end(), i), boxes.end()) << "ray " << k << ", sphere " << i;
    }
  }
  std::printf("  %zu crossings, %zu boxes met, of %zu spheres x 20000 rays\n", crossed, met, s.spheres.size());
  EXPECT_GT(crossed, 15000u);
  EXPECT_LT(met, 20000 * s.spheres.size() / 4);  // it is a filter
}

TEST(SphereBvh, AxisParallelRaysAndOriginInsideDoNotSeeTheSphere) {
  std::vector<Sphere> spheres(9);
  for (int i = 0; i < 9; ++i) {
    spheres[i].center = Vec3(3.0 * i, 0, 0);
    spheres[i].radius = 1;
  }
  const SphereBvh bvh(spheres);
  // Along the x axis, from x = -5: the first sphere, front surface at x = -1.
  Hit h = bvh.nearest({{-5, 0, 0}, {1, 0, 0}}, -1);
  EXPECT_EQ(h.sphere, 0);
  EXPECT_DOUBLE_EQ(h.t, 4.0);
  // Starting inside sphere 2 (the near-plane rule): it is not seen, sphere 3 is.
  h = bvh.nearest({{6.2, 0, 0}, {1, 0, 0}}, -1);
  EXPECT_EQ(h.sphere, 3);
  EXPECT_DOUBLE_EQ(h.t, 8.0 - 6.2);
  // Exactly tangent to the row of spheres (grazing at y = 1) from the side.
  h = bvh.nearest({{-5, 1, 0}, {1, 0, 0}}, -1);
  EXPECT_EQ(h.sphere, scan(spheres, {{-5, 1, 0}, {1, 0, 0}}, -1).sphere);
}

}  // namespace
}  // namespace catoptric
