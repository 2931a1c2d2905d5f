// The painter's plan (drivers/common/paint_plan.hpp) composited as viewers composite fills: each
// shape's exact coverage (the area rasteriser) laid over what is already there, one shape after
// the other. A boundary drawn by two fills leaks what lay beneath into its pixels (conflation);
// a plan without seams gives back the planar subdivision's own exact picture, which the cells
// drawn one by one do not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/paint_plan.hpp"
#include "drivers_vector/vector_test_support.hpp"
#include "forest/file/forest_file.hpp"
#include "import/scene_or_structure.hpp"
#include "methods/ctm/ctm_build.hpp"
#include "methods/ctm/forest_convert.hpp"
#include "scene/scene_load.hpp"

namespace catoptric::test {
namespace {

// The shapes composited with "over", from the background up.
std::vector<double> composite(const forest::Forest& f,
                              const std::vector<drivers::PaintShape>& shapes, int w, int h,
                              const raster::DeviceMap* given = nullptr) {
  std::vector<double> rgb(size_t(w) * h * 3);
  for (size_t p = 0; p < size_t(w) * h; ++p)
    rgb[3 * p] = f.background.r, rgb[3 * p + 1] = f.background.g, rgb[3 * p + 2] = f.background.b;
  const raster::DeviceMap map = given ? *given : detail::device_map(f, w, h);
  raster::BandRaster band(w, h);
  for (const drivers::PaintShape& s : shapes) {
    band.begin(0, h);
    std::vector<forest::Loop> loops;
    for (const auto& l : s.loops) loops.push_back({l, {}});
    band.add_region(loops, map, {1, 1, 1});
    const std::vector<double>& cov = band.coverage();
    const double c[3] = {s.colour.r, s.colour.g, s.colour.b};
    for (size_t p = 0; p < size_t(w) * h; ++p) {
      const double a = std::min(1.0, cov[p]);
      for (int k = 0; k < 3; ++k) rgb[3 * p + k] = rgb[3 * p + k] * (1 - a) + c[k] * a;
    }
  }
  return rgb;
}

// Share of pixels with a channel more than 16/255 from the exact picture.
double share_off(const std::vector<double>& a, const std::vector<double>& b) {
  size_t off = 0;
  for (size_t p = 0; p < a.size() / 3; ++p) {
    double worst = 0;
    for (int k = 0; k < 3; ++k)
      worst = std::max(
          worst, std::abs(std::clamp(a[3 * p + k], 0.0, 1.0) - std::clamp(b[3 * p + k], 0.0, 1.0)));
    off += worst > 16.0 / 255;
  }
  return double(off) / double(a.size() / 3);
}

std::vector<drivers::PaintShape> cells_one_by_one(const forest::Forest& f) {
  std::vector<drivers::PaintShape> out;
  for (const forest::Patch& p : f.subdivision) {
    drivers::PaintShape s;
    s.colour = p.colour.constant;
    for (const forest::Loop& l : p.boundary) s.loops.push_back(l.segments);
    out.push_back(std::move(s));
  }
  return out;
}

TEST(VectorPaintPlan, ComposedOverItIsTheExactPictureForEveryFlatSample) {
  for (const char* name :
       {"two-spheres", "five-balls", "kaleidoscope", "thesis-order-failure", "orthographic"}) {
    const Scene s = load_scene_file(source_path(std::string("samples/") + name + ".json")).scene;
    const forest::Forest f = ctm_to_forest(s, ctm_build(s, CtmOptions{}));
    const drivers::PaintPlan plan = drivers::paint_plan(f);
    ASSERT_TRUE(plan.painter) << name << ": " << plan.why_per_cell;
    const int w = 512, h = int(std::lround(512.0 * s.height / s.width));
    const std::vector<double> exact = reference_raster(f, w, h);
    const double painter = share_off(composite(f, plan.shapes, w, h), exact);
    const double per_cell = share_off(composite(f, cells_one_by_one(f), w, h), exact);
    std::printf(
        "  %s: painter's plan %.4f %% of pixels > 16/255 off (%zu lips, %zu stops), cells one by "
        "one %.3f %%\n",
        name, 100 * painter, plan.lips, plan.stops, 100 * per_cell);
    // What is left (kaleidoscope 0.06 %, the others under 0.02 %) is where three cells meet (a
    // lip ends at its chain's end) and where a reflection's outline runs a grid point inside its
    // mirror's (PaintPlan::unmatched: the cells between are slivers the chains cannot name).
    EXPECT_LT(painter, 0.001) << name;
    // Cells one by one are several times worse: thesis-order-failure, with the fewest edges, 4.9
    // times (5.4 with the chains fitted to their polygons' chords, before the chords were bowed
    // out to their curves, methods/ctm/shared_chains.hpp).
    if (std::string(name) != "two-spheres") {
      EXPECT_GT(per_cell, 4 * std::max(painter, 1e-4)) << name;
    }
  }
}

TEST(VectorPaintPlan, SiblingsAndLimbsGetLipsAndStops) {
  // thesis-order-failure: two reflections in one mirror hide each other (a lip), and one reaches
  // the mirror's limb against the sphere behind it (a lip for that sphere, a stop for the mirror).
  const Scene s = load_scene_file(source_path("samples/thesis-order-failure.json")).scene;
  const forest::Forest f = ctm_to_forest(s, ctm_build(s, CtmOptions{}));
  const drivers::PaintPlan plan = drivers::paint_plan(f);
  ASSERT_TRUE(plan.painter);
  EXPECT_GE(plan.lips, 2u);
  EXPECT_GE(plan.stops, 1u);
  EXPECT_EQ(plan.missing_detours, 0u);
  // One shape per node, parents before children, each in its paint level's place.
  ASSERT_EQ(plan.shapes.size(), f.nodes.size());
  for (size_t k = 1; k < plan.shapes.size(); ++k)
    EXPECT_LE(plan.shapes[k - 1].paint_level, plan.shapes[k].paint_level);
  std::vector<size_t> place(f.nodes.size());
  for (size_t k = 0; k < plan.shapes.size(); ++k) place[plan.shapes[k].node] = k;
  for (size_t n = 0; n < f.nodes.size(); ++n)
    if (f.nodes[n].parent >= 0) {
      EXPECT_LT(place[size_t(f.nodes[n].parent)], place[n]) << n;
    }
}

TEST(VectorPaintPlan, AFlatProteinComposedOverItIsNearlyTheExactPicture) {
  // 3AL1 at depth 1, flat-shaded: hundreds of atoms ~12 px across, most of their pixels limb
  // estimates, many outlines a fraction of a pixel apart. Each estimate is painted right after
  // its mirror: painted after its mirror's whole level, its edge came over the edges of that
  // level's later atoms that nearly touch it, and conflated with them through the gap.
  Scene s = import::load_scene_or_structure(source_path("samples/3al1.pdb")).scene;
  s.shading = Shading::kFlat;
  const int w = 512, h = int(std::lround(512.0 * s.height / s.width));
  CtmOptions o;
  fit_to_output(o, s, w, h);
  const forest::Forest f = ctm_to_forest(s, ctm_build(s, o));
  // Drawn as the drivers draw it at the size it was built for: the estimates' pieces are pixels.
  const raster::DeviceMap map = drawn_device_map(f, w, h);
  const drivers::PaintPlan plan =
      drivers::paint_plan(f, false, drivers::EstimatePaint::kFlat, 1 / map.scale);
  ASSERT_TRUE(plan.painter) << plan.why_per_cell;
  // Not knowing the device, the plan keeps its lips between the pieces.
  const drivers::PaintPlan lipped = drivers::paint_plan(f);
  EXPECT_GT(lipped.lips, plan.lips + 1000);
  size_t estimates = 0, after_mirror = 0;
  for (size_t k = 0; k < plan.shapes.size(); ++k) {
    const uint32_t n = plan.shapes[k].node;
    if (!f.is_estimate(n)) continue;
    ++estimates;
    // Right after the mirror, or after another estimate of the same mirror.
    const uint32_t before = plan.shapes[k - 1].node;
    after_mirror += before == f.cell_owner(n) || f.cell_owner(before) == f.cell_owner(n);
  }
  EXPECT_GT(estimates, 1000u);
  EXPECT_EQ(after_mirror, estimates);
  const std::vector<double> exact = reference_raster(f, w, h, &map);
  const std::vector<double> comp = composite(f, plan.shapes, w, h, &map);
  const double painter = share_off(comp, exact);
  const double per_cell = share_off(composite(f, cells_one_by_one(f), w, h, &map), exact);
  const double with_lips = share_off(composite(f, lipped.shapes, w, h, &map), exact);
  for (int depth : {0}) {
    CtmOptions o0 = o;
    o0.max_depth = depth;
    const forest::Forest f0 = ctm_to_forest(s, ctm_build(s, o0));
    const drivers::PaintPlan p0 =
        drivers::paint_plan(f0, false, drivers::EstimatePaint::kFlat, 1 / map.scale);
    std::printf(
        "  3al1 depth %d: painter %.4f %%\n", depth,
        100 * share_off(composite(f0, p0.shapes, w, h, &map), reference_raster(f0, w, h, &map)));
  }
  std::printf("  3al1, flat: with lips between the pieces %.4f %%\n", 100 * with_lips);
  std::printf(
      "  3al1, flat: painter's plan %.4f %% of pixels > 16/255 off (%zu lips, %zu stops, %zu "
      "irregular), "
      "cells one by one %.3f %%\n",
      100 * painter, plan.lips, plan.stops, plan.irregular, 100 * per_cell);
  // Measured 0.83 % (1.79 % with lips and stops through the estimates, before 2026-12-25),
  // against 0.27 % at depth 0, where what is left is outlines a fraction of a pixel apart with
  // the page between, which no order can draw once (each is anti-aliased against the page).
  EXPECT_LT(painter, 0.0095);
  EXPECT_LT(painter, 0.8 * with_lips);
  EXPECT_GT(per_cell, 2 * painter);
}

TEST(VectorPaintPlan, HandBuiltForestsAreDrawnCellByCell) {
  // The disc fixture's additive view overlaps itself (A and B both cover the lens): no tree.
  const drivers::PaintPlan plan = drivers::paint_plan(fixtures::fixture_discs());
  EXPECT_FALSE(plan.painter);
  EXPECT_FALSE(plan.why_per_cell.empty());
  EXPECT_EQ(plan.shapes.size(), fixtures::fixture_discs().subdivision.size());
  // A phong forest whose driver cannot paint whole fields, likewise.
  EXPECT_FALSE(drivers::paint_plan(fixtures::fixture_phong(), false).painter);
}

}  // namespace
}  // namespace catoptric::test
