// The modified z-buffer (src/methods/mzm/mzm.hpp) against the reference ray tracer with 16 x 16
// samples: the accuracy bar with 4 x 4 samples per pixel in the exact (ray) depth, the thesis's
// depth failing where it is wrong, and the point-sample spans it rasterises regions with.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include "method_accuracy.hpp"

#include "import/import_test_support.hpp"
#include "import/scene_or_structure.hpp"
#include "methods/mzm/mzm.hpp"
#include "methods/shared/reflection_tree.hpp"
#include "methods/shared/region_method.hpp"
#include "picture_check.hpp"
#include "region/region_samples.hpp"
#include "scene/camera.hpp"

namespace catoptric {
namespace {

using test::expect_bar;
using test::method_against_rt;
using test::sample_scene;

// Sizes as in mpa_test.cpp (the references are shared). The z-buffer is point sampled: 4 x 4
// samples meet the bar at 512 pixels; at 256 a pixel is twice as large on the scene and the
// edges need 8 x 8 (rt --spp 4 itself only just meets it there: 99.0% on five-balls).
ImageDiff mzm(const std::string& key, const Scene& scene, int size, int spp = 4,
              const std::string& z = "ray", const std::string& aa = "adaptive") {
  RenderRequest t;
  t.spp = spp;
  t.variants["z"] = z;
  t.variants["aa"] = aa;
  return method_against_rt(key, scene, size, render_mzm, t);
}

TEST(MzmAccuracy, TwoSpheres) {
  expect_bar("two-spheres", mzm("two-spheres", sample_scene("two-spheres"), 512));
}
TEST(MzmAccuracy, FiveBalls) {
  expect_bar("five-balls", mzm("five-balls", sample_scene("five-balls"), 512));
}
// The molecule (103 atoms, depth 3), in the suite since its small reflections are traced along
// their mirror rays instead of searched (docs/mzm.md; 10.6 s -> 1.8 s).
TEST(MzmAccuracy, Molecule) {
  expect_bar("molecule", mzm("molecule", sample_scene("molecule"), 512));
}
// The tree mzm builds marks every reflection under 4 output pixels as sampled, with no
// reflections of its own, and traces the rest as before.
TEST(MzmSampling, SmallReflectionsAreMarkedAndNotSearched) {
  const Scene s = sample_scene("molecule");
  TreeOptions o;
  const PixelGrid grid(512, 320, Camera(s).half_width(), Camera(s).half_height());
  o.tol = default_region_tol(s, grid) / 4;
  o.max_depth = s.max_depth;
  o.pixel = grid.pixel_extent();
  o.search_leaf = Vec2(4 * o.tol);  // as mzm searches
  o.exact_siblings = false;
  o.sample_below_area = 4 * o.min_area();
  const ReflectionTree t = build_reflection_tree(s, o);
  size_t sampled = 0, searched = 0;
  for (const Subtree& st : t.bases)
    for (const TreeNode& n : st.nodes) {
      if (n.level >= s.max_depth) continue;
      if (n.sampled) {
        ++sampled;
        EXPECT_TRUE(n.children.empty());
        EXPECT_LT(n.paint.area(), o.sample_below_area);
      } else if (s.spheres[n.string[0]].reflectance > 0) {
        ++searched;
        EXPECT_GE(n.paint.area(), o.sample_below_area);
      }
    }
  EXPECT_GT(sampled, 100u);
  EXPECT_GT(searched, 10u);
}
// A protein's atoms a few pixels across: PyMOL's il2.pdb (2 084 atoms) as import makes it,
// seen through a field of view 3.125 times narrower at 96 x 96, so that its atoms are as many
// pixels across as in a 428 x 300 picture of the whole (about 5). Along every atom's limb the
// reflections of its neighbours are bands thinner than the child search's samples, and where the
// search left its leaves open the z-buffer showed the mirror's escape: 98.85% of the pixels within
// 4/255 (at 300 x 210 98.17%, at the import size 97.26%). Now the samples there follow their mirror
// rays (TreeOptions::keep_open_leaves; docs/mzm.md, "Open leaves").
TEST(MzmAccuracy, AProteinsLimbsWhereTheSearchLeftItsLeavesOpen) {
  const std::string path = test::pymol_data_file("il2.pdb");  // fails under CI=true if missing
  if (path.empty())
    GTEST_SKIP() << "pymol-data is not installed (scripts/setup-deps.sh); CI must have it";
  Scene scene = import::load_scene_or_structure(path).scene;
  ASSERT_EQ(scene.spheres.size(), 2084u);
  const double pi = std::numbers::pi;
  scene.camera.fov_deg =
      2 * std::atan(std::tan(scene.camera.fov_deg * pi / 360) / 3.125) * 360 / pi;
  scene.width = scene.height = 96;
  expect_bar("il2, its atoms 5 px across", mzm("il2-zoomed", scene, 96));
}

TEST(MzmAccuracy, Orthographic) {
  expect_bar("orthographic", mzm("orthographic", sample_scene("orthographic"), 512));
}
TEST(MzmAccuracy, PhongPair) {
  expect_bar("phong-pair", mzm("phong-pair", sample_scene("phong-pair"), 512));
}

TEST(MzmAccuracy, RandomScenes) {
  for (const auto& [name, scene] : test::accuracy_random_scenes())
    expect_bar(name, mzm(name, scene, 256, 8));
}

TEST(MzmAccuracy, TiltedOrthographic) {
  expect_bar("tilted orthographic",
             mzm("tilted orthographic", test::tilted_orthographic_scene(), 256, 8));
}

// A z-buffer is point sampled: one sample a pixel leaves staircase edges that sampling 4 x 4
// smooths; the error must fall with the samples (without the adaptive refinement, which would
// hide the difference).
TEST(MzmSampling, MoreSamplesPerPixelAreMoreAccurate) {
  const Scene s = sample_scene("two-spheres");
  const ImageDiff one = mzm("two-spheres", s, 512, 1, "ray", "none"),
                  four = mzm("two-spheres", s, 512, 4, "ray", "none");
  std::cout << "[ accuracy ] spp 1: " << one.summary() << "\n[ accuracy ] spp 4: " << four.summary()
            << "\n";
  EXPECT_GT(one.mean_abs, 2 * four.mean_abs);
  EXPECT_LT(one.within_4, four.within_4);
}

// The adaptive anti-aliasing renders a pixel whose 4 x 4 samples differ by more than 3/255
// again with 16 x 16: that pixel is then exactly the z-buffer's at --spp 16 (same tree: the
// tolerance is fixed here, as it otherwise follows the samples), every other pixel exactly the
// plain 4 x 4 one. And it is closer to the ray tracer than the plain 4 x 4 on a small picture,
// where edges are many of the pixels (five-balls at 64 px).
TEST(MzmAdaptive, RefinedPixelsAreTheZBufferAtFourTimesTheSamples) {
  const Scene s = sample_scene("five-balls");
  RenderRequest req = test::sized_request(s, 96);
  req.tol = 2 * Camera(s).half_height() / 96 / 64;
  auto render = [&](int spp, const char* aa) {
    RenderRequest r = req;
    r.spp = spp;
    r.variants["aa"] = aa;
    Image img(r.width, r.height);
    render_mzm(s, r, img);
    return img;
  };
  const Image adaptive = render(4, "adaptive"), plain = render(4, "none"), fine = render(16, "none");
  size_t refined = 0, pixels = size_t(req.width) * req.height;
  for (size_t p = 0; p < pixels; ++p) {
    bool is_fine = true, is_plain = true;
    for (int k = 0; k < 3; ++k) {
      is_fine = is_fine && adaptive.rgb[3 * p + k] == fine.rgb[3 * p + k];
      is_plain = is_plain && adaptive.rgb[3 * p + k] == plain.rgb[3 * p + k];
    }
    EXPECT_TRUE(is_fine || is_plain) << "pixel " << p;
    refined += is_fine && !is_plain;
  }
  EXPECT_GT(refined, pixels / 50);  // the edges
  EXPECT_LT(refined, pixels / 2);   // not everything

  const ImageDiff a = mzm("five-balls", s, 64, 4), n = mzm("five-balls", s, 64, 4, "ray", "none");
  std::cout << "[ accuracy ] 64 px, adaptive: " << a.summary() << "\n[ accuracy ] 64 px, none: " << n.summary() << "\n";
  EXPECT_LT(a.mean_abs, 0.5 * n.mean_abs);
  EXPECT_GT(a.within_4, n.within_4);
}

TEST(MzmThesisDepth, FailsWhereTheRadicalPlaneCutsTheMirror) {
  const Scene s = test::farther_centre_in_front_scene();
  ASSERT_TRUE(test::radical_plane_cuts(s, 0, 1, 2)) << "premise";
  const ImageDiff thesis = mzm("farther-centre", s, 256, 4, "thesis");
  const ImageDiff ray = mzm("farther-centre", s, 256, 8, "ray");
  std::cout << "[ accuracy ] thesis z: " << thesis.summary() << "\n";
  EXPECT_FALSE(thesis.meets_bar()) << thesis.summary();
  EXPECT_GT(thesis.mean_abs, 1.5 / 255) << thesis.summary();
  EXPECT_GT(thesis.max_abs, 150.0 / 255) << thesis.summary();
  expect_bar("ray z, same scene", ray);
}

TEST(MzmThreads, PictureDoesNotDependOnTheThreadCount) {
  const Scene s = sample_scene("five-balls");
  RenderRequest req = test::sized_request(s, 96);
  req.spp = 2;
  Image one(req.width, req.height), two(req.width, req.height);
  req.threads = 1;
  render_mzm(s, req, one);
  req.threads = 3;
  render_mzm(s, req, two);
  EXPECT_EQ(one.rgb, two.rgb);
}

// Two rectangles sharing an edge, one with a hole: every sample centre belongs to exactly the
// regions it lies in, none on a shared edge to both.
TEST(RegionSamples, SpansCountTheCentresInsideAndShareEdgesWithoutOverlap) {
  const Grid grid(1.0);
  const PixelGrid px(40, 40, 1.0, 1.0);  // pixel 0.05
  const Region left = Region::rectangle(grid, -0.5, -0.5, 0.0, 0.5);
  const Region right = Region::rectangle(grid, 0.0, -0.5, 0.5, 0.5)
                           .subtract(Region::rectangle(grid, 0.1, -0.1, 0.3, 0.1));
  const PixelBox all{0, 0, 40, 40};
  SampleSpans a, b;
  region_sample_spans(left, px, all, a);
  region_sample_spans(right, px, all, b);
  std::vector<int> hits(1600, 0);
  for (const SampleSpans* s : {&a, &b})
    for (int r = 0; r < 40; ++r)
      for (auto [c0, c1] : (*s)[r])
        for (int c = c0; c < c1; ++c) ++hits[r * 40 + c];
  int inside = 0;
  for (int r = 0; r < 40; ++r)
    for (int c = 0; c < 40; ++c) {
      const double x = px.x_at(c), y = px.y_at(r);
      const bool in =
          std::abs(x) < 0.5 && std::abs(y) < 0.5 && !(x > 0.1 && x < 0.3 && std::abs(y) < 0.1);
      EXPECT_EQ(hits[r * 40 + c], in ? 1 : 0) << r << "," << c;
      inside += in;
    }
  EXPECT_EQ(inside, 20 * 20 - 4 * 4);
}

// The CLI's picture, decoded by netpbm, against the independent oracle (tests/oracle/), with
// the thesis's depth and with the ray depth (both right on this scene).
TEST(MzmCli, RenderWithTheThesisDepth) {
  const std::string dir = test::temp_dir();
  const std::string scene = test::source_path("samples/two-spheres.json");
  const auto r = test::run_cli("render " + scene + " --method mzm --z thesis --spp 8 -o " + dir +
                               "/x.png -q --size 128x96");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(test::picture_against_oracle(dir + "/x.png", scene).met());
  const auto ray = test::run_cli("render " + scene + " --method mzm --spp 8 -o " + dir +
                                 "/y.png -q --size 128x96");
  ASSERT_EQ(ray.exit_code, 0) << ray.err;
  EXPECT_TRUE(test::picture_against_oracle(dir + "/y.png", scene).met());
}

}  // namespace
}  // namespace catoptric
