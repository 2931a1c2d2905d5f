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
#include "methods/ctm/ctm_build.hpp"
#include "methods/ctm/forest_convert.hpp"
#include "scene/scene_load.hpp"

namespace catoptric::test {
namespace {

// The shapes composited with "over", from the background up.
std::vector<double> composite(const forest::Forest& f,
                              const std::vector<drivers::PaintShape>& shapes, int w, int h) {
  std::vector<double> rgb(size_t(w) * h * 3);
  for (size_t p = 0; p < size_t(w) * h; ++p)
    rgb[3 * p] = f.background.r, rgb[3 * p + 1] = f.background.g, rgb[3 * p + 2] = f.background.b;
  const raster::DeviceMap map = detail::device_map(f, w, h);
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
    if (std::string(name) != "two-spheres")
      EXPECT_GT(per_cell, 4 * std::max(painter, 1e-4)) << name;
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
  // One shape per node, parents before children.
  ASSERT_EQ(plan.shapes.size(), f.nodes.size());
  for (size_t k = 1; k < plan.shapes.size(); ++k)
    EXPECT_LE(f.nodes[plan.shapes[k - 1].node].level, f.nodes[plan.shapes[k].node].level);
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
