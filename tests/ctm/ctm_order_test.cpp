// Who hides whom: the base order by the power of the eye against ray casting, and the forest's
// independence of the thread count.
#include <gtest/gtest.h>

#include <random>

#include "methods/ctm/ctm_build.hpp"
#include "region/reflection_children.hpp"
#include "methods/rt/raytrace.hpp"
#include "scene/random_scene.hpp"

namespace catoptric {
namespace {

TEST(CtmOrder, PowerOrderAgreesWithRayCasting) {
  for (int random_seed = 0; random_seed < 40; ++random_seed) {
    RandomSceneOptions opt;
    opt.spheres = 6;
    opt.orthographic = random_seed % 4 == 3;
    const Scene s = random_scene(random_seed, opt);
    const std::vector<int> order = base_sphere_order(s);
    std::vector<int> rank(s.spheres.size());
    for (size_t i = 0; i < order.size(); ++i) rank[order[i]] = int(i);
    const RayTracer rt(s, 0);
    const Camera& cam = rt.camera();
    std::mt19937_64 rng(random_seed);
    std::uniform_real_distribution<double> u(-1, 1);
    int checked = 0;
    for (int k = 0; k < 4000; ++k) {
      const Ray ray = cam.eye_ray(u(rng) * cam.half_width(), u(rng) * cam.half_height());
      // Every pair of spheres this ray meets: the one met first must rank first.
      std::vector<std::pair<double, int>> hits;
      for (int i = 0; i < int(s.spheres.size()); ++i) {
        const double t = ray_sphere_front(ray, s.spheres[i].center, s.spheres[i].radius);
        if (t != kNoHit) hits.push_back({t, i});
      }
      std::sort(hits.begin(), hits.end());
      for (size_t a = 1; a < hits.size(); ++a) {
        EXPECT_LT(rank[hits[a - 1].second], rank[hits[a].second]) << "random seed " << random_seed;
        ++checked;
      }
    }
    if (random_seed < 4) {
      EXPECT_GT(checked, 0);
    }
  }
}

TEST(CtmOrder, ForestDoesNotDependOnThreadCount) {
  RandomSceneOptions opt;
  opt.spheres = 5;
  opt.max_depth = 3;
  const Scene s = random_scene(77, opt);
  CtmOptions a, b;
  a.threads = 1;
  b.threads = 3;
  const CtmResult ra = ctm_build(s, a), rb = ctm_build(s, b);
  ASSERT_EQ(ra.nodes.size(), rb.nodes.size());
  for (size_t i = 0; i < ra.nodes.size(); ++i) {
    EXPECT_EQ(ra.nodes[i].string, rb.nodes[i].string);
    EXPECT_EQ(ra.nodes[i].visible.loops(), rb.nodes[i].visible.loops());
  }
}

}  // namespace
}  // namespace catoptric
