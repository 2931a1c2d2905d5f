// The CTM's picture (its forest rasterised with exact area coverage) against the reference ray
// tracer with 16 x 16 samples per pixel, at 512 pixels: mean absolute difference at most
// 1/255 per channel and 99% of pixels within 4/255, on the samples and on random scenes. The
// references come from tests/reference_cache.hpp (rendered once per ctest run).
#include <gtest/gtest.h>

#include "import/import_test_support.hpp"
#include "import/scene_or_structure.hpp"
#include "methods/ctm/ctm_build.hpp"
#include "methods/ctm/ctm_render.hpp"
#include "methods/method.hpp"
#include "methods/method_accuracy.hpp"
#include "raster/image_compare.hpp"
#include "reference_cache.hpp"
#include "region/reflection_region.hpp"
#include "scene/camera.hpp"
#include "scene/random_scene.hpp"
#include "scene/scene_load.hpp"
#include "test_support.hpp"

namespace catoptric {
namespace {

using test::expect_bar;

// The options `render --method ctm` builds with (a raster at the build's size).
CtmOptions raster_options() {
  CtmOptions o;
  o.measure_below_px = kRasterMeasureBelowPixels;
  return o;
}

ImageDiff ctm_against_rt(const Scene& scene, int size, int depth = -1, CtmResult* stats = nullptr,
                         const CtmOptions& options = raster_options()) {
  RenderRequest req = test::sized_request(scene, size);
  req.max_depth = depth;
  Image ctm(req.width, req.height);
  RenderRequest ref = req;
  ref.spp = 16;
  render_ctm(scene, req, options, ctm, stats);
  return compare_images(ctm, test::rt_reference(scene, ref));  // once per ctest run
}

Scene sample(const char* name) { return load_scene_file(test::source_path(std::string("samples/") + name)).scene; }

TEST(CtmAccuracy, TwoSpheres) { expect_bar("two-spheres", ctm_against_rt(sample("two-spheres.json"), 512)); }
TEST(CtmAccuracy, FiveBalls) { expect_bar("five-balls", ctm_against_rt(sample("five-balls.json"), 512)); }
TEST(CtmAccuracy, Orthographic) { expect_bar("orthographic", ctm_against_rt(sample("orthographic.json"), 512)); }
TEST(CtmAccuracy, PhongColourFields) { expect_bar("phong-pair", ctm_against_rt(sample("phong-pair.json"), 512)); }
// The kaleidoscope (depth 6, K = 0.88, thin reflections hugging the rims) is the hardest
// sample for the contour tracer.
TEST(CtmAccuracy, Kaleidoscope) { expect_bar("kaleidoscope", ctm_against_rt(sample("kaleidoscope.json"), 512)); }
// A tilted orthographic camera (tests/methods/method_accuracy.hpp). The exhaustive search this
// layer had missed two reflections here, FE (F seen in E, at pixel (20, 445) of the 384 x 512
// picture) and JA (at (255, 480)): 98.95% within 4/255, max 90/255. The certified cell search
// (region/child_search.hpp) finds both.
TEST(CtmAccuracy, TiltedOrthographic) {
  expect_bar("tilted orthographic", ctm_against_rt(test::tilted_orthographic_scene(), 512));
}
// The molecule (103 spheres, depth 3) at full depth: its build takes a few seconds since the
// certified cell search (region/child_search.hpp).
// `render --method ctm --size` larger than the scene's image (the registry's ctm, as the CLI and
// the bench call it): the forest is traced at a quarter of the output pixel, not of the scene's
// (default_region_tol). Until 2026-12-23 it was the scene's: five-balls with a 128-row image
// drawn at 512 had 98.91% of pixels within 4/255 (a miss) and 48/255 at worst; now 99.74%, 16/255.
TEST(CtmAccuracy, RenderedLargerThanTheSceneTracesAtTheOutputPixel) {
  Scene scene = sample("five-balls.json");
  scene.width = scene.height = 128;
  const ImageDiff d = test::method_against_rt("five-balls at 128 drawn at 512", scene, 512,
                                              find_render_method("ctm")->render, RenderRequest{});
  expect_bar("five-balls at 128 drawn at 512", d);
  EXPECT_LT(d.max_abs, 30.0 / 255) << d.summary();
}

TEST(CtmAccuracy, Molecule) { expect_bar("molecule", ctm_against_rt(sample("molecule.json"), 512)); }

// A real protein fragment from its PDB file (491 atom balls of 4 to 6 px, phong), with
// reflections off (depth 0). Most of each ball is limb or highlight, where the field at a
// pixel's centre is far from the pixel's mean: the raster gives each pixel the field's mean
// over its part of the patch (98.56% of pixels within 4/255 with
// the pixel centre, 99.65% at the centroids of mesh pieces' parts, 99.72% with the rows' means of
// raster/sample_rows.hpp).
TEST(CtmAccuracy, ImportedProteinWithoutReflections) {
  const Scene scene = import::load_scene_or_structure(test::source_path("samples/3al1.pdb")).scene;
  expect_bar("3al1 at depth 0", ctm_against_rt(scene, 512, 0));
}

// The same at import's defaults (depth 1), the figure of issue 14: every ball's limb reflects
// the neighbours behind it in bands thinner than a pixel. Before the raster took a phong
// patch's coverage from its boundary and the CTM measured the open leaves of its cell search
// (limb estimates, docs/ctm.md), 94.0% of pixels were within 4/255; with the first alone 97.7%.
TEST(CtmAccuracy, ImportedProteinAtImportsDefaults) {
  const Scene scene = import::load_scene_or_structure(test::source_path("samples/3al1.pdb")).scene;
  ASSERT_EQ(scene.max_depth, 1);
  CtmResult stats;
  expect_bar("3al1 at depth 1", ctm_against_rt(scene, 512, -1, &stats));
  size_t estimates = 0;
  for (const CtmNode& n : stats.nodes) estimates += n.estimate;
  EXPECT_GT(estimates, 1000u);
}

// The limb estimates' leaves sampled again until a doubling of their samples moves the pixel by
// at most 3/255 (LimbEstimateOptions::settled_change), not only while their spacing is above
// 2 tol: on the protein at import's defaults the picture comes closer to the ray tracer's (on
// PyMOL's il2.pdb, whose atoms are smaller, about 98.9% -> 99.12% within 4/255, docs/ctm.md).
TEST(CtmAccuracy, EstimatesSampledUntilTheirMeansSettle) {
  const Scene scene = import::load_scene_or_structure(test::source_path("samples/3al1.pdb")).scene;
  CtmOptions unsettled = raster_options();
  unsettled.estimate_settled_change = -1;
  const ImageDiff with = ctm_against_rt(scene, 512), without = ctm_against_rt(scene, 512, -1, nullptr, unsettled);
  std::printf("  3al1 at depth 1: %s settled, %s without\n", with.summary().c_str(), without.summary().c_str());
  EXPECT_GT(with.within_4, without.within_4 + 1e-4);  // measured: 99.81% against 99.75%
  EXPECT_LT(with.mean_abs, without.mean_abs);
}

// A large protein: PyMOL's 1tii.pdb (5 684 atoms, 3 to 6 px across at 512 x 440) at import's
// defaults (depth 1). Nearly every pixel is limb, so nearly every pixel's colour is an
// estimate's measured mean, and its sampling error comes on top of what the pixel budget lets
// leave out (2/255). With the estimates settled at 6/255 98.74% of its pixels were within
// 4/255 (a miss, mean 0.36/255), at 3/255 (kSettledChange) 99.11% (docs/ctm.md, "Limb
// estimates").
TEST(CtmAccuracy, ALargeProteinAtImportsDefaults) {
  const std::string path = test::pymol_data_file("1tii.pdb");  // fails under CI=true if missing
  if (path.empty())
    GTEST_SKIP() << "pymol-data is not installed (scripts/setup-deps.sh); CI must have it";
  const Scene scene = import::load_scene_or_structure(path).scene;
  ASSERT_EQ(scene.spheres.size(), 5684u);
  expect_bar("1tii at depth 1", ctm_against_rt(scene, 512));
}

// Small atoms at their import size: PyMOL's il2.pdb (2 084 atoms about 10 px across) at import's
// defaults, 800 x 561. Most pixels of such a picture are on an atom's outline, where an outline
// d px off changes the pixel by d times the contrast: with the chains fitted within a fifth of
// the quarter-pixel tolerance and the tracer's chords within a quarter of it, 98.71% of its
// pixels were within 4/255 (a miss, too dark three to one on the lit side of the outlines);
// fitted within 0.07 tol with the fewest cubics, from chords within tol / 8, 99.69%
// (docs/ctm.md, "Edges of small balls").
TEST(CtmAccuracy, SmallAtomsAtTheirImportSize) {
  const std::string path = test::pymol_data_file("il2.pdb");  // fails under CI=true if missing
  if (path.empty())
    GTEST_SKIP() << "pymol-data is not installed (scripts/setup-deps.sh); CI must have it";
  const Scene scene = import::load_scene_or_structure(path).scene;
  ASSERT_EQ(scene.width, 800);
  ASSERT_EQ(scene.height, 561);
  expect_bar("il2 at 800 x 561", ctm_against_rt(scene, 800));
}

// The same protein imported flat (colour plus reflection, the thesis's shading), where a white
// atom reflected at K = 0.3 is 76/255 brighter than the background it replaces: most of the
// pixels still off were limb estimates whose 4 x 4 samples missed a sliver along the limb, and
// 40% of a flat atom's pixels are limb. Sampling a leaf again where three of its neighbours
// were (LimbEstimateOptions::beside_refined) takes it over the bar: 98.90% -> 99.13%.
TEST(CtmAccuracy, AFlatProteinAtItsImportSize) {
  const std::string path = test::pymol_data_file("il2.pdb");  // fails under CI=true if missing
  if (path.empty())
    GTEST_SKIP() << "pymol-data is not installed (scripts/setup-deps.sh); CI must have it";
  Scene scene = import::load_scene_or_structure(path).scene;
  scene.shading = Shading::kFlat;  // as `catoptric import --shading flat`: lights unused
  CtmOptions without = raster_options();
  without.estimate_beside_refined = 0;
  const ImageDiff with = ctm_against_rt(scene, 800),
                  alone = ctm_against_rt(scene, 800, -1, nullptr, without);
  std::printf("  without the neighbours' rule: %s\n", alone.summary().c_str());
  expect_bar("flat il2 at 800 x 561", with);
  EXPECT_GT(with.within_4, alone.within_4 + 1e-3);
}

// Drawn at 512 x 326, not its scene's aspect (800 x 510): the output pixels are rectangles,
// and the CTM counts in them (docs/ctm.md, "The output's pixel and the tolerance"), so every
// limb estimate, a leaf's measured mean, lies inside one output pixel. With square leaves of
// the pixel's height they drifted across the columns by up to 0.65 px (97.98% within 4/255).
TEST(CtmAccuracy, AtASizeOfAnotherAspectEachEstimateLiesInOnePixel) {
  const Scene scene = import::load_scene_or_structure(test::source_path("samples/3al1.pdb")).scene;
  const RenderRequest req = test::sized_request(scene, 512);
  ASSERT_EQ(req.height, 326);
  CtmOptions opt;
  fit_to_output(opt, scene, req.width, req.height);
  const Camera cam(scene);
  const PixelGrid grid(req.width, req.height, cam.half_width(), cam.half_height());
  ASSERT_GT(std::abs(grid.pixel_extent().x / grid.pixel_extent().y - 1), 1e-3);  // not square
  const CtmResult r = ctm_build(scene, opt);
  size_t estimates = 0, straddling = 0;
  const double slack = 1e-9 * cam.half_height();  // the region grid's rounding
  for (const CtmNode& n : r.nodes) {
    if (!n.estimate) continue;
    ++estimates;
    const BBox2 b = n.visible.bbox();
    const double i = std::floor(grid.col_of(0.5 * (b.x0 + b.x1))), j = std::floor(grid.row_of(0.5 * (b.y0 + b.y1)));
    const double x0 = grid.x_at(i) - 0.5 * grid.pixel_extent().x, y1 = grid.y_at(j) + 0.5 * grid.pixel_extent().y;
    straddling += b.x0 < x0 - slack || b.x1 > x0 + grid.pixel_extent().x + slack ||
                  b.y1 > y1 + slack || b.y0 < y1 - grid.pixel_extent().y - slack;
  }
  EXPECT_GT(estimates, 1000u);
  EXPECT_EQ(straddling, 0u) << "of " << estimates << " estimates";
}

// A thumbnail of the protein: at 128 and 64 px every pixel holds several atoms' limbs, each
// reflecting its neighbours; traced to the scene's tolerance, counted in the thumbnail's pixels,
// its estimates refined to the tolerance's scale (docs/ctm.md). With estimates refined once
// only, 64 px had 98.36% within 4/255.
TEST(CtmAccuracy, ThumbnailsOfAProteinMeetTheBar) {
  const Scene scene = import::load_scene_or_structure(test::source_path("samples/3al1.pdb")).scene;
  expect_bar("3al1 at 128", ctm_against_rt(scene, 128));
  expect_bar("3al1 at 64", ctm_against_rt(scene, 64));
}

// Every component of every cell is an outer loop (counter-clockwise) with its holes: Clipper's
// tree put a hole at the top where the limb estimates' pixel squares meet at a corner, and
// components() made it a component of its own, painted over its estimate (a pixel of 3AL1
// saturated at 800 x 510, 158/255 off the ray tracer). And no pixel of 3AL1 at 512 is far off.
TEST(CtmAccuracy, CellComponentsAreOuterLoopsWithTheirHoles) {
  const Scene scene = import::load_scene_or_structure(test::source_path("samples/3al1.pdb")).scene;
  const CtmResult r = ctm_build(scene, CtmOptions{});
  size_t components = 0;
  for (size_t i = 0; i < r.cells.size(); ++i)
    for (const Region& piece : r.cells[i].components()) {
      ++components;
      const std::vector<Polygon> loops = piece.loops();
      ASSERT_FALSE(loops.empty());
      // Twice the area, exactly, in the region's grid steps (degenerate loops: 0).
      __int128 area = 0;
      const Polygon& outer = loops.front();
      const Grid& g = piece.grid();
      for (size_t k = 0; k < outer.size(); ++k) {
        const Vec2 a = outer[k], b = outer[(k + 1) % outer.size()];
        area += __int128(g.to_fixed(a.x)) * g.to_fixed(b.y) - __int128(g.to_fixed(b.x)) * g.to_fixed(a.y);
      }
      EXPECT_GE(double(area), 0) << "node " << i << ": a component whose first loop is a hole";
    }
  EXPECT_GT(components, 10000u);
  const ImageDiff d = ctm_against_rt(scene, 512);
  EXPECT_LT(255 * d.max_abs, 30.0) << d.summary();
}

// A size of nearly, not exactly, the scene's aspect (800 x 510 at 512 x 326, what `catoptric
// accuracy` picks): the forest must be drawn on the spec's pixel grid, as rt samples it. Drawn
// letterboxed (one scale, centred), every ball was off by up to 0.3 px towards the middle and
// its outline 4/255 to 70/255 off: 95.9% of pixels within 4/255 on 3AL1 drawn flat. A grid of
// small white balls on black spans the width, so the outlines near the edges show it.
TEST(CtmAccuracy, SizeOfNearlyTheScenesAspectUsesTheSpecPixelGrid) {
  std::string spheres;
  for (int i = 0; i < 15; ++i)
    for (int j = 0; j < 7; ++j)
      spheres += std::string(spheres.empty() ? "" : ",") + "{\"center\": [" + std::to_string((i - 7) * 0.52) + ", " +
                 std::to_string((j - 3) * 0.52) + ", 0], \"radius\": 0.17, \"color\": [1, 1, 1], \"reflectance\": 0}";
  const Scene scene = parse_scene(R"({"format": "catoptric-scene/1",
      "camera": {"eye": [0, 0, 10], "look_at": [0, 0, 0], "fov_deg": 45},
      "image": {"width": 800, "height": 510}, "background": [0, 0, 0], "max_depth": 0,
      "shading": "flat", "spheres": [)" + spheres + "]}",
                                  "grid").scene;
  expect_bar("ball grid at 512 x 326", ctm_against_rt(scene, 512));
}

// Phong balls of a few pixels (the classic molecule figure at figure size): most of each ball
// is limb, where the field falls off like a square root and a colour mesh of one-pixel
// pieces is off by up to 40/255. The raster takes the mean of the forest's exact field over each
// pixel's part of a patch (BandRaster::use_exact_field). 253 balls of 3.5 px radius: with the
// mesh's colours 98.42% of pixels within 4/255 (max 46.5/255), with the field at the mesh
// pieces' centroids 99.06% (max 29.1/255), with the field's means 99.63% (max 10.2/255).
TEST(CtmAccuracy, SmallPhongBallsTakeTheExactField) {
  std::string spheres;
  for (int i = 0; i < 23; ++i)
    for (int j = 0; j < 11; ++j)
      spheres += std::string(spheres.empty() ? "" : ",") + "{\"center\": [" + std::to_string((i - 11) * 0.34) + ", " +
                 std::to_string((j - 5) * 0.34) + ", " + std::to_string(0.3 * ((i * 7 + j) % 3)) +
                 "], \"radius\": 0.11, \"color\": [0.9, 0.5, 0.3], \"reflectance\": 0, \"diffuse\": 0.85, \"specular\": 0.4, \"shininess\": 40}";
  const Scene scene = parse_scene(R"({"format": "catoptric-scene/1",
      "camera": {"eye": [0, 0, 10], "look_at": [0, 0, 0], "fov_deg": 45},
      "image": {"width": 800, "height": 500}, "background": [0.05, 0.05, 0.08], "max_depth": 0,
      "shading": "phong", "ambient": 0.1,
      "lights": [{"direction": [1, 0.4, 0.5], "color": [1, 1, 0.95]}, {"direction": [-1, 0, 0.6], "color": [0.25, 0.25, 0.3]}],
      "spheres": [)" + spheres + "]}",
                                  "phong grid").scene;
  expect_bar("small phong balls at 512 x 320", ctm_against_rt(scene, 512));
}

TEST(CtmAccuracy, RandomScenes) {
  // 2..12 spheres at depths 1..4, a fixed set.
  const int configs[][2] = {{2, 1}, {3, 4}, {5, 2}, {7, 3}, {12, 1}, {4, 3}};
  for (int k = 0; k < 6; ++k) {
    RandomSceneOptions opt;
    opt.spheres = configs[k][0];
    opt.max_depth = configs[k][1];
    const Scene s = random_scene(test::random_seed_base(1000) + k, opt);
    expect_bar("random " + std::to_string(k) + " (" + std::to_string(s.spheres.size()) + " spheres, depth " +
                   std::to_string(opt.max_depth) + ")",
               ctm_against_rt(s, 512));
  }
}

// Phong forests beyond phong-pair: random scenes lit by two lights, shininess up to 400 (highlights
// a few pixels wide), each seen whole and zoomed in on a sphere's limb (a fifth of the field of
// view), where the raster's pixel means (raster/sample_rows.hpp) meet limbs, highlights and
// thin reflections at once.
TEST(CtmAccuracy, RandomPhongScenesWholeAndZoomed) {
  const double shininess[] = {10, 40, 120, 400};
  for (int k = 0; k < 3; ++k) {
    RandomSceneOptions opt;
    opt.spheres = 4 + 2 * k;
    opt.max_depth = 2;
    opt.width = 320, opt.height = 240;
    Scene s = random_scene(2000 + k, opt);
    s.shading = Shading::kPhong;
    s.lights = {{normalize(Vec3(-0.5, 0.7, 1)), {1, 1, 0.95}}, {normalize(Vec3(0.8, -0.2, 0.6)), {0.3, 0.3, 0.35}}};
    for (size_t i = 0; i < s.spheres.size(); ++i) {
      Sphere& sp = s.spheres[i];
      sp.diffuse = 0.8, sp.specular = 0.6, sp.shininess = shininess[(i + k) % 4];
    }
    expect_bar("random phong " + std::to_string(k), ctm_against_rt(s, 320));
    const Sphere& target = s.spheres[size_t(k) % s.spheres.size()];
    const Vec3 limb = target.center + target.radius * Vec3(0.7, 0.7, 0);
    s.camera.look_at = limb;
    s.camera.fov_deg /= 5;
    CtmResult zoomed;
    expect_bar("random phong " + std::to_string(k) + " zoomed on a limb", ctm_against_rt(s, 320, -1, &zoomed));
    size_t reflections = 0;  // the view holds the limb and what it reflects, not background
    for (const CtmNode& n : zoomed.nodes) reflections += n.level > 0;
    EXPECT_GE(reflections, 3u) << "random phong " << k;
  }
}

// A sphere centred on the eye-mirror axis: symmetric, so its reflection's contour is a circle
// concentric with the mirror's outline. Behind the mirror that reflection is a hairline annulus
// at the limb (about 0.1 pixel wide here), thinner than the tracer's quadtree leaf; the tracer
// then returned only its outer loop, i.e. the whole disc, and the CTM painted B's colour over
// all of A (3.0/255 mean, 4.7% of pixels off by up to 137/255). Now such hollow components
// are dropped (reflection_region.hpp). In front of the mirror the reflection is a concentric
// disc.
TEST(CtmStability, SphereOnTheEyeMirrorAxis) {
  for (const double z : {-4.0, 4.0}) {
    Scene s;
    s.width = 640, s.height = 480, s.max_depth = 3;
    s.background = {0.05, 0.05, 0.1};
    s.spheres = {make_sphere("A", {0, 0, 0}, 1, {0.7, 0.2, 0.15}, 0.7),
                 make_sphere("B", {0, 0, z}, z < 0 ? 1.5 : 0.5, {0.15, 0.25, 0.8}, 0.6)};
    expect_bar(z < 0 ? "axis, B behind A" : "axis, B in front of A", ctm_against_rt(s, 512));
  }
}

// A sphere of radius 10 beside the eye, seen over 120 degrees: its projection is unbounded (the
// outline a hyperbola branch), so there is no ellipse to sample, and the tracer found nothing
// in the image window: B was missing from the picture (10.4/255 mean, 79% within 4/255). Its
// region is now the convex trace of its cone clipped to the window (reflection_region.cpp).
// The same scene as the bench's "huge sphere by the eye".
TEST(CtmStability, HugeSphereBesideTheEye) {
  const Vec3 eye{0, 0, 10}, p = normalize(Vec3(0.3, 0, 1));
  const Vec3 d = normalize(p - eye);
  const Vec3 m = d - 2 * dot(d, p) * p;  // the mirror ray at p
  Scene s;
  s.width = 640, s.height = 480, s.max_depth = 2;
  s.background = {0.05, 0.05, 0.1};
  s.camera.eye = eye;
  s.camera.fov_deg = 12;
  s.spheres = {make_sphere("A", {0, 0, 0}, 1, {0.15, 0.15, 0.15}, 0.85),
               make_sphere("B", p + 5.0 * m + Vec3(0, 9.8, 0), 10, {0.15, 0.6, 0.2}, 0.2),
               make_sphere("C", p + 8.5 * m, 0.3, {0.7, 0.2, 0.15}, 0.2)};
  const Camera cam(s);
  ASSERT_TRUE(sphere_outline(cam, s.spheres[1], 1e-4).empty());  // premise: unbounded
  expect_bar("huge sphere beside the eye", ctm_against_rt(s, 512));
}

// Reflections under 4 output pixels are sampled for what they reflect instead of searched
// (CtmOptions::sample_below_px, docs/ctm.md): a sampled node has no children but limb
// estimates, and the picture meets the bar as the fully searched one does, on the samples where
// most nodes are small (the molecule: 1 600 of its 1 900 level-1 reflections) and deepest (the
// kaleidoscope, depth 6), each within 0.2 % of the searched build's share of pixels off.
TEST(CtmSampling, SmallReflectionsAreSampledAndThePictureHolds) {
  for (const char* name : {"molecule.json", "kaleidoscope.json"}) {
    const Scene s = sample(name);
    CtmResult sampled, searched;
    CtmOptions off;
    off.sample_below_px = 0;
    const ImageDiff a = ctm_against_rt(s, 512, -1, &sampled), b = ctm_against_rt(s, 512, -1, &searched, off);
    expect_bar(name, a);
    std::printf("[ sampling ] %s: %.3f%% of pixels within 4/255 sampled, %.3f%% searched\n", name,
                100 * a.within_4, 100 * b.within_4);
    EXPECT_GE(a.within_4, b.within_4 - 0.002) << name;
    size_t n_sampled = 0;
    for (const CtmLevelStats& l : sampled.levels) n_sampled += l.sampled;
    EXPECT_GT(n_sampled, 10u) << name;
    const double px = 4 * sampled.tol;
    for (const CtmNode& n : sampled.nodes) {
      if (n.estimate || n.visible.area() >= 4 * px * px) continue;
      for (int c : n.children) EXPECT_TRUE(sampled.nodes[size_t(c)].estimate) << name;
    }
  }
}

TEST(CtmPruning, DepthEightFiveBallsBuildsASmallFractionAndStaysAccurate) {
  CtmResult stats;
  const ImageDiff d = ctm_against_rt(sample("five-balls.json"), 512, 8, &stats);
  expect_bar("five-balls depth 8", d);
  double possible = 0;
  for (int l = 0; l <= 8; ++l) possible += 5 * std::pow(4.0, l);
  std::cout << "[ pruning ] " << stats.nodes.size() << " nodes built of " << possible << " possible\n";
  EXPECT_LT(double(stats.nodes.size()), 0.01 * possible);
  // Pruning and sampling, not emptiness, are what stop the tree: nodes were cut for size or
  // contribution, were too small to search for reflections (their regions sampled), or were
  // seen in too few pixels to trace (measured).
  ASSERT_EQ(stats.levels.size(), 9u);
  size_t stopped = 0;
  for (const CtmLevelStats& l : stats.levels)
    stopped += l.pruned_area + l.pruned_contribution + l.sampled + l.measured;
  EXPECT_GT(stopped, 100u);
}

}  // namespace
}  // namespace catoptric
