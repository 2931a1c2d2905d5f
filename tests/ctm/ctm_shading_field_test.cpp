// The forest's exact colour field (forest/shading_field.hpp, evaluated from the file's SHAD
// section) against the CTM's own chain shading (src/region/chain_shading.hpp), which the ray
// tracer's tests pin down: equal wherever the chain hits, continuous where it stops hitting.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "forest/file/forest_file.hpp"
#include "forest/shading_field.hpp"
#include "methods/ctm/ctm_build.hpp"
#include "methods/ctm/forest_convert.hpp"
#include "region/chain_shading.hpp"
#include "scene/scene_load.hpp"
#include "test_support.hpp"

namespace catoptric {
namespace {

TEST(CtmShadingField, FieldFromTheFileEqualsTheChainShading) {
  const Scene s = load_scene_file(test::source_path("samples/phong-pair.json")).scene;
  CtmOptions o;
  o.max_depth = 2;
  const CtmResult ctm = ctm_build(s, o);
  const forest::Forest g =
      forest::decode_forest(forest::encode_forest(ctm_to_forest(s, ctm)), "mem.cpf");
  ASSERT_TRUE(g.shading.has_value());
  ASSERT_EQ(g.shading->spheres.size(), s.spheres.size());
  const Camera cam(s);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(-g.camera.half_width, g.camera.half_width),
      uy(-g.camera.half_height, g.camera.half_height);
  size_t hits = 0;
  double worst = 0;
  for (uint32_t node = 0; node < g.nodes.size(); ++node) {
    std::vector<int> string(g.nodes[node].string.begin(), g.nodes[node].string.end());
    for (int k = 0; k < 4000; ++k) {
      const double x = ux(rng), y = uy(rng);
      ChainColour cc;
      if (!chain_colour(s, cam, string, ctm.max_depth, x, y, cc)) continue;
      ++hits;
      const forest::Colour c = forest::shading_field(g, node, x, y);
      worst = std::max({worst, std::abs(c.r - cc.total.x), std::abs(c.g - cc.total.y),
                        std::abs(c.b - cc.total.z)});
    }
  }
  EXPECT_GT(hits, 400u);  // the reflections are small: most points miss their chains
  EXPECT_LT(worst, 1e-9) << "over " << hits << " points";
}

TEST(CtmShadingField, FieldGoesOnContinuouslyPastTheLimb) {
  const Scene s = load_scene_file(test::source_path("samples/phong-pair.json")).scene;
  CtmOptions o;
  o.max_depth = 0;
  const CtmResult ctm = ctm_build(s, o);
  const forest::Forest f = ctm_to_forest(s, ctm);
  const Camera cam(s);
  // Along a horizontal line through sphere 0's node: where the ray leaves the sphere (found by
  // bisection), the field on either side of the limb agrees to 1e-4.
  const std::vector<int> string(f.nodes[0].string.begin(), f.nodes[0].string.end());
  auto inside = [&](double x) {
    ChainColour cc;
    return chain_colour(s, cam, string, 0, x, 0.0, cc);
  };
  const double w = f.camera.half_width, step = 2 * w / 4000;
  int crossings = 0;
  for (double x = -w; x + step < w; x += step) {
    if (inside(x) == inside(x + step)) continue;
    ++crossings;
    double lo = x, hi = x + step;
    for (int k = 0; k < 60; ++k) (inside((lo + hi) / 2) == inside(lo) ? lo : hi) = (lo + hi) / 2;
    const forest::Colour a = forest::shading_field(f, 0, lo, 0.0),
                         b = forest::shading_field(f, 0, hi, 0.0);
    EXPECT_LT(std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b), 1e-4)
        << "at x = " << lo;
  }
  EXPECT_EQ(crossings, 2);
}

}  // namespace
}  // namespace catoptric
