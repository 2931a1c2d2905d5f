// The modified painter's algorithm (src/methods/mpa/mpa.hpp) against the reference ray tracer with
// 16 x 16 samples: the accuracy bar (mean <= 1/255, 99% of pixels within 4/255) in the exact
// order on the samples and random scenes, and the thesis's order failing where it is wrong.
#include <gtest/gtest.h>

#include "import/scene_or_structure.hpp"
#include "method_accuracy.hpp"
#include "methods/mpa/mpa.hpp"
#include "picture_check.hpp"

namespace catoptric {
namespace {

using test::expect_bar;
using test::method_against_rt;
using test::sample_scene;

// The samples at the bar's 512 pixels; the random scenes and the failure scene at 256 to keep
// both methods' suites near a minute on 2 cores (the references are shared with mzm_test.cpp).
ImageDiff mpa(const std::string& key, const Scene& scene, int size,
              const std::string& order = "exact") {
  RenderRequest t;
  t.variants["order"] = order;
  return method_against_rt(key, scene, size, render_mpa, t);
}

TEST(MpaAccuracy, TwoSpheres) {
  expect_bar("two-spheres", mpa("two-spheres", sample_scene("two-spheres"), 512));
}
TEST(MpaAccuracy, FiveBalls) {
  expect_bar("five-balls", mpa("five-balls", sample_scene("five-balls"), 512));
}
// The molecule (103 atoms, depth 3) and the kaleidoscope (depth 6): most of their reflections
// are under 4 output pixels, and what those reflect is traced along their mirror rays, 4 x 4 per
// pixel, instead of searched (docs/mpa.md).
TEST(MpaAccuracy, MoleculeAndKaleidoscope) {
  expect_bar("molecule", mpa("molecule", sample_scene("molecule"), 512));
  expect_bar("kaleidoscope", mpa("kaleidoscope", sample_scene("kaleidoscope"), 512));
}
TEST(MpaAccuracy, Orthographic) {
  expect_bar("orthographic", mpa("orthographic", sample_scene("orthographic"), 512));
}
TEST(MpaAccuracy, PhongPair) {
  expect_bar("phong-pair", mpa("phong-pair", sample_scene("phong-pair"), 512));
}

// 3AL1 (491 phong atoms a few pixels across) at depth 0 and at import's default depth 1.
// Before 2026-12-23 mpa missed the bar on both (512 x 326: 96.4% and 95.0% of pixels within
// 4/255 at 400 px wide): each pixel took the phong field at its centre, which near a ball's limb
// and at a highlight narrower than the pixel is far from the pixel's mean; the base spheres were
// laid over each other with their coverage as alpha, which darkens the pixels where two outlines
// meet; and the limbs showed only their mirror's escape colour where the search's open leaves
// hide reflections in bands thinner than a pixel (docs/mpa.md, "3AL1").
TEST(MpaAccuracy, ImportedProtein) {
  Scene scene = import::load_scene_or_structure(test::source_path("samples/3al1.pdb")).scene;
  ASSERT_EQ(scene.max_depth, 1);
  const ImageDiff d1 = mpa("3al1", scene, 512);
  expect_bar("3al1 at depth 1", d1);
  // Every limb estimate kept (docs/mpa.md, "Estimates kept"): 99.86% measured; left out while
  // the pixel budget had room, as the CTM does for its file, 99.53%.
  EXPECT_GE(d1.within_4, 0.997) << "3al1 at depth 1: " << d1.summary();
  scene.max_depth = 0;
  expect_bar("3al1 at depth 0", mpa("3al1 at depth 0", scene, 512));
}

TEST(MpaAccuracy, RandomScenes) {
  for (const auto& [name, scene] : test::accuracy_random_scenes())
    expect_bar(name, mpa(name, scene, 256));
}

TEST(MpaAccuracy, TiltedOrthographic) {
  expect_bar("tilted orthographic",
             mpa("tilted orthographic", test::tilted_orthographic_scene(), 256));
}

TEST(MpaLookupTable, OtherSpheresByDistanceFromTheCentreNearestFirst) {
  Scene s;
  for (double x : {0.0, 10.0, 3.0, -5.0}) {
    Sphere sp;
    sp.center = {x, 0, 0};
    sp.radius = 1;
    s.spheres.push_back(sp);
  }
  const auto table = painter_lookup_table(s);
  ASSERT_EQ(table.size(), 4u);
  EXPECT_EQ(table[0], (std::vector<int>{2, 3, 1}));
  EXPECT_EQ(table[1], (std::vector<int>{2, 0, 3}));
  EXPECT_EQ(table[3], (std::vector<int>{0, 2, 1}));
}

// Q (big, centre farther from the mirror's centre) hides most of P's reflection in the mirror;
// the thesis's sort paints P's reflection last, over Q's.
TEST(MpaThesisOrder, FailsWhereTheRadicalPlaneCutsTheMirror) {
  const Scene s = test::farther_centre_in_front_scene();
  ASSERT_TRUE(test::radical_plane_cuts(s, 0, 1, 2)) << "premise";
  const auto table = painter_lookup_table(s);
  ASSERT_EQ(table[0].front(), 2) << "premise: P's centre is the nearer to M's";
  const ImageDiff thesis = mpa("farther-centre", s, 256, "thesis");
  const ImageDiff exact = mpa("farther-centre", s, 256, "exact");
  std::cout << "[ accuracy ] thesis order: " << thesis.summary() << "\n";
  EXPECT_FALSE(thesis.meets_bar()) << thesis.summary();
  EXPECT_GT(thesis.mean_abs, 1.5 / 255) << thesis.summary();
  EXPECT_GT(thesis.max_abs, 150.0 / 255) << thesis.summary();
  expect_bar("exact order, same scene", exact);
}

TEST(MpaThreads, PictureDoesNotDependOnTheThreadCount) {
  const Scene s = sample_scene("five-balls");
  RenderRequest req = test::sized_request(s, 96);
  Image one(req.width, req.height), two(req.width, req.height);
  req.threads = 1;
  render_mpa(s, req, one);
  req.threads = 3;
  render_mpa(s, req, two);
  EXPECT_EQ(one.rgb, two.rgb);
}

// The CLI's picture, decoded by netpbm, against the independent oracle (tests/oracle/): the bar
// in either order (the thesis's order is right on this scene).
TEST(MpaCli, RenderWritesThePicture) {
  const std::string dir = test::temp_dir();
  const std::string scene = test::source_path("samples/two-spheres.json");
  const auto r =
      test::run_cli("render " + scene + " --method mpa -o " + dir + "/x.png -q --size 128x96");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(test::picture_against_oracle(dir + "/x.png", scene).met());
  const auto thesis = test::run_cli("render " + scene + " --method mpa --order thesis -o " + dir +
                                  "/y.png -q --size 128x96");
  ASSERT_EQ(thesis.exit_code, 0) << thesis.err;
  EXPECT_TRUE(test::picture_against_oracle(dir + "/y.png", scene).met());
}

}  // namespace
}  // namespace catoptric
