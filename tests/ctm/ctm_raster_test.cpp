// The shared rasteriser (src/raster/coverage_raster.hpp) on real phong forests from the CTM:
// a patch's coverage is its boundary's, whatever its colour mesh looks like, and the limb
// estimates (methods/shared/limb_estimates.hpp) are pieces of their mirror's cell.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <stdexcept>

#include "forest/file/forest_file.hpp"
#include "forest/memory_forest_source.hpp"
#include "import/scene_or_structure.hpp"
#include "methods/ctm/ctm_build.hpp"
#include "methods/ctm/forest_convert.hpp"
#include "raster/band_render.hpp"
#include "raster/coverage_raster.hpp"
#include "raster/image_compare.hpp"
#include "reference_cache.hpp"
#include "scene/random_scene.hpp"
#include "scene/scene_load.hpp"
#include "test_support.hpp"

namespace catoptric {
namespace {

// A cluster of phong mirrors at depth 1: every ball's cell has holes where its neighbours are
// reflected, so its colour mesh runs along many curved edges.
Scene phong_cluster() {
  return parse_scene(R"({"format": "catoptric-scene/1",
      "camera": {"eye": [0, 0, 9], "look_at": [0, 0, 0], "fov_deg": 40},
      "image": {"width": 240, "height": 160}, "background": [0.1, 0.1, 0.12], "max_depth": 1,
      "shading": "phong", "ambient": 0.15,
      "lights": [{"direction": [-0.6, 0.7, 1], "color": [1, 1, 0.97]}],
      "spheres": [
        {"center": [-1.1, 0, 0], "radius": 1, "color": [0.9, 0.2, 0.2], "reflectance": 0.4, "diffuse": 0.85, "specular": 0.35, "shininess": 40},
        {"center": [1.1, 0.1, -0.3], "radius": 1, "color": [0.2, 0.3, 0.9], "reflectance": 0.4, "diffuse": 0.85, "specular": 0.35, "shininess": 40},
        {"center": [0, 1.6, -0.6], "radius": 0.6, "color": [0.9, 0.9, 0.9], "reflectance": 0.4, "diffuse": 0.85, "specular": 0.35, "shininess": 40},
        {"center": [0.2, -1.5, 0.4], "radius": 0.5, "color": [0.3, 0.8, 0.3], "reflectance": 0.4, "diffuse": 0.85, "specular": 0.35, "shininess": 40}
      ]})",
                     "phong cluster")
      .scene;
}

std::vector<double> coverage_of(const forest::Forest& f, int width, int height, bool meshes) {
  raster::BandRaster band(width, height);
  band.begin(0, height);
  band.use_exact_field(&f);
  const double scale = width / (2 * f.camera.half_width);
  const raster::DeviceMap map{scale, width / 2.0, height / 2.0};
  for (forest::Patch p : f.subdivision) {
    if (!meshes) p.colour.mesh.clear(), p.colour.tree.clear();
    band.add_patch(p, map);
  }
  return band.coverage();
}

// Drawn with its mesh pieces' own coverage, a phong cell left slivers uncovered along curved
// edges and where a Coons patch folds: the summed coverage inside the picture fell to 0.94 in
// places, and the background showed through (3AL1 at depth 1: 95.2% of pixels within 4/255 of
// the ray tracer). The mesh now gives only the colour, and a phong patch covers exactly what
// its boundary covers, the same as the patch drawn flat.
TEST(CtmRaster, PhongMeshTakesItsCoverageFromTheBoundary) {
  const Scene s = phong_cluster();
  const forest::Forest f = ctm_to_forest(s, ctm_build(s, CtmOptions{}));
  ASSERT_TRUE(f.shading.has_value());
  size_t meshes = 0;
  for (const forest::Patch& p : f.subdivision) meshes += !p.colour.is_constant();
  ASSERT_GT(meshes, 4u);
  const int w = 480, h = 320;
  const std::vector<double> with_mesh = coverage_of(f, w, h, true), flat = coverage_of(f, w, h, false);
  double worst = 0;
  for (size_t i = 0; i < flat.size(); ++i) worst = std::max(worst, std::abs(with_mesh[i] - flat[i]));
  EXPECT_LT(worst, 1e-12);
  // The test sees the balls: coverage 1 on a tenth of the pixels. (Not "at most 1": where
  // cells' fitted chains cross near a junction, neighbouring cells overlap by slivers, up to
  // 0.04 of a pixel here; that is the chains', drawn flat or not.)
  size_t full = 0;
  for (double c : flat) full += c > 1 - 1e-9;
  EXPECT_GT(full, size_t(w * h / 10));
}

// Limb estimates are pieces of their mirror's visible region, in one colour, without children;
// their strings repeat the mirror's sphere, and the forest's patches of them are flat in both
// views, a phong forest's too. five-balls (flat) and the phong random scene of the viewer tests.
void expect_estimates_are_pieces_of_their_mirrors_cells(const Scene& s) {
  const CtmResult ctm = ctm_build(s, CtmOptions{});
  size_t estimates = 0;
  for (size_t i = 0; i < ctm.nodes.size(); ++i) {
    const CtmNode& n = ctm.nodes[i];
    if (!n.estimate) continue;
    ++estimates;
    ASSERT_GE(n.parent, 0);
    const CtmNode& mirror = ctm.nodes[size_t(n.parent)];
    EXPECT_TRUE(n.children.empty());
    ASSERT_GE(n.string.size(), 2u);
    EXPECT_EQ(n.string[0], n.string[1]);
    EXPECT_EQ(n.level, mirror.level + 1);
    EXPECT_LE(n.visible.subtract(mirror.visible).area(), 1e-9 * n.visible.area());
    for (int c : mirror.children) {
      if (size_t(c) != i) {
        EXPECT_LE(n.visible.intersect(ctm.nodes[size_t(c)].visible).area(), 1e-9 * n.visible.area());
      }
    }
  }
  EXPECT_GT(estimates, 0u) << "these limbs should need estimates";
  const forest::Forest f = ctm_to_forest(s, ctm);
  for (uint32_t i = 0; i < f.nodes.size(); ++i) EXPECT_EQ(f.is_estimate(i), ctm.nodes[i].estimate);
  for (const forest::Patch& p : f.subdivision) {
    if (ctm.nodes[p.node].estimate) {
      EXPECT_TRUE(p.colour.is_constant());
    }
  }
  for (const forest::Patch& p : f.additive) {
    if (ctm.nodes[p.node].estimate) {
      EXPECT_TRUE(p.colour.is_constant());
    }
  }
}

TEST(CtmRaster, LimbEstimatesArePiecesOfTheirMirrorsCell) {
  expect_estimates_are_pieces_of_their_mirrors_cells(
      load_scene_file(test::source_path("samples/five-balls.json")).scene);
  RandomSceneOptions o;
  o.spheres = 6, o.max_depth = 2, o.width = 512, o.height = 384;
  Scene s = random_scene(13, o);
  s.shading = Shading::kPhong;
  s.lights = {{normalize(Vec3{1, 2, 3}), {0.9, 0.9, 0.85}}};
  for (Sphere& sp : s.spheres) sp.specular = 0.5, sp.shininess = 30;
  expect_estimates_are_pieces_of_their_mirrors_cells(s);
}

// `catoptric info` says how many nodes of each level are limb estimates.
TEST(CtmRaster, InfoCountsLimbEstimates) {
  const Scene s = load_scene_file(test::source_path("samples/five-balls.json")).scene;
  const forest::Forest f = ctm_to_forest(s, ctm_build(s, CtmOptions{}));
  std::map<uint32_t, size_t> per_level;
  for (uint32_t n = 0; n < f.nodes.size(); ++n)
    if (f.is_estimate(n)) ++per_level[f.nodes[n].level];
  ASSERT_FALSE(per_level.empty());
  const std::string path = test::temp_dir() + "/five-balls.cpf";
  forest::write_forest_file(f, path);
  const test::RunResult r = test::run_cli("info '" + path + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const auto& [level, count] : per_level)
    EXPECT_NE(r.out.find("level " + std::to_string(level) + ": ") , std::string::npos);
  for (const auto& [level, count] : per_level)
    EXPECT_NE(r.out.find(", of which " + std::to_string(count) + " limb estimates"), std::string::npos) << r.out;
}

// The forest drawn at width x height by the banded rasteriser, estimates blended or flat.
Image draw_forest(const forest::Forest& f, int width, int height, bool flat_estimates) {
  forest::MemoryForestSource source(f);
  raster::RasterJob job;
  job.width = width, job.height = height;
  job.map.scale = width / (2 * f.camera.half_width);
  job.map.ox = width / 2.0, job.map.oy = height / 2.0;
  job.background = f.background;
  job.threads = 2;
  job.flat_estimates = flat_estimates;
  Image out(width, height);
  raster::render_bands(source, job, out);
  return out;
}

// The forest made for the exact rasteriser alone (ForestUse::kRaster: no trapezoids, an
// additive view without meshes, phong cells without meshes, ColourField::exact_only) draws the
// same picture, bit for bit, as the forest made for every driver: phong and flat, at two sizes.
TEST(CtmRaster, RasterForestDrawsTheDrawingForestsPicture) {
  for (const Scene& s : {phong_cluster(), load_scene_file(test::source_path("samples/five-balls.json")).scene}) {
    const CtmResult ctm = ctm_build(s, CtmOptions{});
    const forest::Forest drawing = ctm_to_forest(s, ctm, 0, ForestUse::kDrawing);
    const forest::Forest raster = ctm_to_forest(s, ctm, 0, ForestUse::kRaster);
    size_t trapezoids = 0, meshes = 0, exact_only = 0;
    for (const forest::Patch& p : raster.subdivision) {
      trapezoids += p.trapezoids.size();
      meshes += p.colour.mesh.size() + p.colour.tree.size();
      exact_only += p.colour.exact_only;
    }
    // The test sees a lighter forest.
    EXPECT_EQ(trapezoids, 0u);
    EXPECT_EQ(meshes, 0u);
    if (raster.shading) {
      EXPECT_GT(exact_only, 10u);
      // It has no meshes to store: the writer refuses it rather than write flat cells.
      EXPECT_THROW(forest::encode_forest(raster), std::logic_error);
    }
    for (int width : {240, 613}) {
      const int height = width * s.height / s.width;
      EXPECT_TRUE(draw_forest(drawing, width, height, false).rgb ==
                  draw_forest(raster, width, height, false).rgb)
          << "width " << width;
    }
  }
}

// Small flat balls seen orthographically, so each outline is an exact circle (a flat forest's
// chains keep their area; a phong forest's do not, methods/ctm/shared_chains.hpp): the forest's
// regions, drawn with exact coverage at the scene's size, cover the balls' exact area. The
// outlines' cubics used to lie inside their circles all along (SharedChains::fit_chain's
// keep_area): 36 balls 4 to 12 px across covered 0.63% less than their area, an outline 0.013 px
// inside on average; now 0.12%, which is the rasteriser's flattening of the cubics into chords
// (1/256 px, raster/coverage_raster.hpp).
TEST(CtmRaster, SmallBallsCoverTheirArea) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> jitter(-3, 3), radius(2, 6);
  std::string spheres;
  double exact = 0;
  for (int k = 0; k < 36; ++k) {
    const double x = -105 + 35 * (k % 6) + jitter(rng), y = -105 + 35 * (k / 6) + jitter(rng),
                 r = radius(rng);
    exact += M_PI * r * r;
    spheres += std::string(k ? "," : "") + "{\"center\": [" + std::to_string(x) + ", " +
               std::to_string(y) + ", 0], \"radius\": " + std::to_string(r) +
               ", \"color\": [1, 1, 1], \"reflectance\": 0}";
  }
  const Scene s = parse_scene(R"({"format": "catoptric-scene/1",
      "camera": {"projection": "orthographic", "eye": [0, 0, 50], "look_at": [0, 0, 0], "up": [0, 1, 0], "height": 256},
      "image": {"width": 256, "height": 256}, "background": [0, 0, 0], "max_depth": 0, "spheres": [)" +
                                  spheres + "]}",
                              "small balls")
                      .scene;
  const forest::Forest f = ctm_to_forest(s, ctm_build(s, CtmOptions{}));
  double covered = 0;
  for (double c : coverage_of(f, 256, 256, false)) covered += c;  // one pixel is one unit squared
  EXPECT_NEAR(covered / exact, 1, 0.0025) << covered << " against " << exact;
}

// A limb estimate is one measured colour over a piece of one of the build's pixels. The raster
// paints it over its mirror's exact field, blended (forest/estimate_blend.hpp), as the vector
// drivers do: at the build's size that is the same picture to the estimate's own sampling, and
// drawn larger it keeps the mirror's shading where a flat piece shows a square. Checked against
// the ray tracer, independent of both: 3AL1 (491 phong atoms, depth 1) built at 160 x 102, where
// most of every atom is estimates, drawn at its build size and at 4 x.
TEST(CtmRaster, BlendedLimbEstimatesAreCloserToTheRayTracerWhenDrawnLarger) {
  Scene s = import::load_scene_or_structure(test::source_path("samples/3al1.pdb")).scene;
  s.width = 160, s.height = 102;
  const forest::Forest f = ctm_to_forest(s, ctm_build(s, CtmOptions{}));
  size_t estimates = 0;
  for (uint32_t n = 0; n < f.nodes.size(); ++n) estimates += f.is_estimate(n);
  ASSERT_GT(estimates, 1000u);
  for (int zoom : {1, 4}) {
    const int w = zoom * s.width, h = zoom * s.height;
    RenderRequest ref;
    ref.width = w, ref.height = h, ref.spp = 8;
    const Image& rt = test::rt_reference(s, ref);
    const ImageDiff blended = compare_images(draw_forest(f, w, h, false), rt);
    const ImageDiff flat = compare_images(draw_forest(f, w, h, true), rt);
    SCOPED_TRACE("zoom " + std::to_string(zoom) + ": blended " + blended.summary() + "; flat " +
                 flat.summary());
    if (zoom == 1) {
      // The same picture but for the estimates' sampling of their mirror's field.
      EXPECT_NEAR(blended.mean_abs, flat.mean_abs, 0.05 / 255);
      EXPECT_NEAR(blended.within_4, flat.within_4, 0.002);
    } else {
      EXPECT_LT(blended.mean_abs, 0.9 * flat.mean_abs);
      EXPECT_GT(blended.within_4, flat.within_4 + 0.01);
    }
  }
}

}  // namespace
}  // namespace catoptric
