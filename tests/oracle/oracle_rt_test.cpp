// The reference ray tracer against the independent oracle (tests/oracle/): both at 8 x 8
// samples per pixel, within the accuracy bar (mean <= 1/255, 99% of pixels within 4/255), on
// every sample and on 20 random perspective and 20 random tilted orthographic scenes. The
// oracle reads each sample's JSON itself and writes the random scenes as JSON for the engine's
// loader, so the loader is checked too.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "methods/method.hpp"
#include "methods/rt/rt_method.hpp"
#include "oracle/oracle_random.hpp"
#include "oracle/oracle_trace.hpp"
#include "scene/scene_load.hpp"
#include "test_support.hpp"

namespace catoptric {
namespace {

constexpr int kSamples = 8;  // N x N per pixel, for both

// The largest width <= 128 (or height, for portrait scenes) that keeps the aspect exactly.
void small_size(int width, int height, int& w, int& h) {
  const bool landscape = width >= height;
  const int a = landscape ? width : height, b = landscape ? height : width;
  int big = 128;
  while (big > 1 && (long(big) * b) % a != 0) --big;
  const int small = int(long(big) * b / a);
  w = landscape ? big : small;
  h = landscape ? small : big;
}

oracle::BarCheck rt_against_oracle(const std::string& name, const oracle::OScene& os,
                                   const Scene& scene) {
  int w, h;
  small_size(os.width, os.height, w, h);
  // Not vacuous: spheres fill part of the picture and reflections are seen in them.
  const oracle::Tracer tracer(os);
  const oracle::Content seen = oracle::content(tracer, w, h);
  EXPECT_GE(seen.spheres, 0.05) << name;
  EXPECT_GE(seen.reflections, 0.002) << name;
  RenderRequest req;
  req.width = w, req.height = h, req.spp = kSamples, req.max_depth = os.max_depth;
  Image rt(w, h);
  render_raytrace(scene, req, rt);
  const std::vector<double> want = oracle::render(tracer, w, h, kSamples);
  const oracle::BarCheck c = oracle::bar_check(rt.rgb, want);
  std::printf(
      "[ oracle ] %s (%dx%d, %zu spheres, depth %d%s%s; %.0f%% spheres, %.1f%% reflections): "
      "mean %.2g/255, %.2f%% within 4/255, max %.2g/255\n",
      name.c_str(), w, h, os.spheres.size(), os.max_depth,
      os.camera.orthographic ? ", orthographic" : "", os.phong ? ", phong" : "", seen.spheres * 100,
      seen.reflections * 100, c.mean * 255, c.within_4 * 100, c.max * 255);
  return c;
}

void expect_bar(const std::string& name, const oracle::BarCheck& c) {
  EXPECT_LE(c.mean, 1.0 / 255) << name;
  EXPECT_GE(c.within_4, 0.99) << name;
}

class OracleSample : public testing::TestWithParam<const char*> {};

TEST_P(OracleSample, RayTracerMeetsTheBar) {
  const std::string path = test::source_path(std::string("samples/") + GetParam() + ".json");
  oracle::OScene os = oracle::load_scene_json(path);
  Scene scene = load_scene_file(path).scene;
  // The molecule (103 spheres) at depth 2: the oracle tests every sphere on every ray.
  if (os.spheres.size() > 50) os.max_depth = 2;
  expect_bar(GetParam(), rt_against_oracle(GetParam(), os, scene));
}

INSTANTIATE_TEST_SUITE_P(Samples, OracleSample,
                         testing::Values("two-spheres", "five-balls", "kaleidoscope", "molecule",
                                         "orthographic", "phong-pair", "thesis-order-failure"));

class OracleRandom : public testing::TestWithParam<int> {};

void random_case(int k, bool orthographic) {
  const oracle::OScene os =
      oracle::random_scene(uint64_t((orthographic ? 8000 : 7000) + k), orthographic);
  const Scene scene = parse_scene(oracle::scene_json(os), "random.json").scene;
  ASSERT_EQ(scene.camera.projection == Projection::kOrthographic, orthographic);
  const std::string name =
      std::string(orthographic ? "tilted orthographic " : "perspective ") + std::to_string(k);
  expect_bar(name, rt_against_oracle(name, os, scene));
}

TEST_P(OracleRandom, Perspective) {
  random_case(GetParam(), false);
}
TEST_P(OracleRandom, TiltedOrthographic) {
  random_case(GetParam(), true);
}

INSTANTIATE_TEST_SUITE_P(Scenes, OracleRandom, testing::Range(0, 20));

}  // namespace
}  // namespace catoptric
