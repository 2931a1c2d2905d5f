// The hierarchy must answer exactly as a scan of every sphere does. The scan is written here,
// not taken from SphereBvh: it calls the intersection primitive (core/ray.hpp) on every sphere,
// so the comparison checks the hierarchy's traversal bit for bit; the primitive itself is
// checked against the independent oracle's intersection (tests/oracle/).
#include <gtest/gtest.h>

#include <random>

#include "methods/rt/sphere_bvh.hpp"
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
    else if (o >= 0)
      EXPECT_NEAR(t_oracle, a.t, 1e-12 * (1 + a.t)) << "ray " << k;
  }
  EXPECT_GT(hits, 5000);
  EXPECT_LT(disagreements, 5);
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
