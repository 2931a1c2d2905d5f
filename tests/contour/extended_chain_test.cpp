// ExtendedChain::outline_sign against ExtendedChain::outline: the same sign at every point,
// also at points bisected onto the outline to the last bit, where a value computed with other
// rounding would disagree.
#include <gtest/gtest.h>

#include <random>

#include "contour/extended_chain.hpp"
#include "scene/random_scene.hpp"

namespace catoptric {
namespace {

TEST(ExtendedChain, OutlineSignAgreesWithOutlineEverywhereAndOnTheBoundary) {
  std::mt19937 rng(5);
  int points = 0, on_boundary = 0, chain_broken = 0;
  for (int s = 0; s < 24; ++s) {
    RandomSceneOptions o;
    o.spheres = 3 + s % 5;
    o.orthographic = s % 6 == 5;
    const Scene scene = random_scene(300 + s, o);
    const Camera cam(scene);
    const int n = int(scene.spheres.size());
    std::uniform_int_distribution<int> pick(0, n - 1);
    std::uniform_real_distribution<double> ux(-cam.half_width(), cam.half_width()), uy(-cam.half_height(), cam.half_height());
    for (int c = 0; c < 6; ++c) {
      std::vector<int> chain{pick(rng)};
      for (int l = 1 + c % 3; l > 1; --l) {
        int next = pick(rng);
        while (next == chain.back()) next = pick(rng);
        chain.push_back(next);
      }
      int x = pick(rng);
      while (x == chain.front()) x = pick(rng);
      const ExtendedChain ec(scene, cam, chain);
      auto full = [&](Vec2 p) {
        Vec2 g;
        return ec.outline(p, x, g);
      };
      std::vector<Vec2> inside, outside;
      for (int k = 0; k < 1500; ++k) {
        const Vec2 p{ux(rng), uy(rng)};
        const double f = full(p), sg = ec.outline_sign(p, x);
        ASSERT_EQ(f < 0, sg < 0) << "chain " << c << " of scene " << s << " at " << p.x << ", " << p.y;
        (f < 0 ? inside : outside).push_back(p);
        bool exists = false;
        ec.ray(p, &exists);
        if (!exists) ++chain_broken;
        ++points;
      }
      // Bisected onto the outline until the two ends are neighbouring doubles.
      for (size_t k = 0; k < std::min(inside.size(), outside.size()) && k < 40; ++k) {
        Vec2 a = inside[k], b = outside[k];
        for (int it = 0; it < 200; ++it) {
          const Vec2 m = 0.5 * (a + b);
          if (m == a || m == b) break;
          const double f = full(m), sg = ec.outline_sign(m, x);
          ASSERT_EQ(f < 0, sg < 0) << "on the outline, chain " << c << " of scene " << s;
          (f < 0 ? a : b) = m;
          ++on_boundary;
        }
      }
    }
  }
  EXPECT_GT(on_boundary, 2000);
  EXPECT_GT(chain_broken, 1000);  // the other path, through outline() itself, is taken too
  EXPECT_GT(points, 200000);
}

}  // namespace
}  // namespace catoptric
