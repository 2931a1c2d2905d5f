// Reflections measured instead of traced (child_regions' measured_leaves, docs/ctm.md): a
// candidate the cell search sees in at most a few leaves is not traced, and its region is
// claimed to lie in the leaves it was seen in and the unresolved ones, which the caller
// samples. Checked against the same candidates traced: every traced region of a measured
// candidate lies in those leaves (within the tracer's tolerance), and the candidates that are
// still traced come out exactly as before; and the leaves are the output pixels' squares. On
// the molecule's nodes of levels 0 and 1, random scenes and tight clusters.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "methods/ctm/ctm_build.hpp"
#include "region/reflection_children.hpp"
#include "region/zoom_family.hpp"
#include "scene/random_scene.hpp"
#include "scene/scene_load.hpp"
#include "test_support.hpp"

namespace catoptric {
namespace {

struct Totals {
  size_t nodes = 0, measured = 0, checked_area = 0;
  double measured_area = 0, outside_area = 0;
};

// Every node of levels 0 and 1 of the scene's forest (built tracing every candidate) has its
// children found twice: tracing all, and measuring below `k` leaves.
void check_scene(const Scene& scene, size_t k, size_t max_nodes, Totals& t, const std::string& name) {
  CtmOptions all;
  all.measure_below_px = 0;
  all.max_depth = std::min(scene.max_depth, 2);
  const CtmResult forest = ctm_build(scene, all);
  const Camera cam(scene);
  const ContributionBounds bounds(scene, all.max_depth);
  const double tol = forest.tol, leaf = 4 * tol;
  size_t done = 0;
  for (const CtmNode& node : forest.nodes) {
    if (node.estimate || node.level > 1 || done >= max_nodes) continue;
    ++done, ++t.nodes;
    const int remaining = all.max_depth - node.level - 1;
    ChildRegionStats traced_stats, measured_stats;
    const std::vector<ChildRegion> traced = child_regions(scene, cam, node.string, node.visible, node.weight, remaining,
                                                          bounds, all.min_contribution, tol, &traced_stats);
    const std::vector<ChildRegion> measured =
        child_regions(scene, cam, node.string, node.visible, node.weight, remaining, bounds, all.min_contribution, tol,
                      &measured_stats, kDefaultLatticeCells, nullptr, k);
    EXPECT_EQ(traced_stats.measured, 0u);
    std::map<int, const ChildRegion*> kept;
    for (const ChildRegion& c : measured) kept[c.sphere] = &c;
    // The leaves the caller samples, each widened by the tracer's tolerance (the traced outline
    // lies within tol of the true one, and is pushed out by tol along the parent's outline).
    std::vector<Region> leaves;
    // The leaves are the output pixel grid's squares (side 4 tol from the image's lower left
    // corner), so that an estimate is a pixel's mean.
    for (const Box2& b : measured_stats.unresolved_leaves) {
      const double i = (b.lo.x + cam.half_width()) / leaf, j = (b.lo.y + cam.half_height()) / leaf;
      ASSERT_NEAR(i, std::round(i), 1e-6) << name;
      ASSERT_NEAR(j, std::round(j), 1e-6) << name;
      ASSERT_NEAR(b.hi.x - b.lo.x, leaf, 1e-9 * leaf) << name;
      ASSERT_NEAR(b.hi.y - b.lo.y, leaf, 1e-9 * leaf) << name;
    }
    for (const Box2& b : measured_stats.unresolved_leaves)
      leaves.push_back(Region::rectangle(forest.grid, b.lo.x - 2 * tol, b.lo.y - 2 * tol, b.hi.x + 2 * tol,
                                         b.hi.y + 2 * tol));
    for (const ChildRegion& c : traced) {
      const auto it = kept.find(c.sphere);
      if (it != kept.end()) {
        // Still traced: the same region.
        EXPECT_NEAR(it->second->region.area(), c.region.area(), 1e-12 * leaf * leaf)
            << name << ": the traced child " << c.sphere << " of node " << format_reflection_string(scene, node.string);
        continue;
      }
      ++t.measured;
      const BBox2 cb = c.region.bbox();
      std::vector<const Region*> near;
      for (const Region& l : leaves)
        if (l.bbox().overlaps(cb)) near.push_back(&l);
      const double outside = c.region.subtract_all(near).area();
      t.measured_area += c.region.area() / (leaf * leaf);
      t.outside_area += outside / (leaf * leaf);
      ++t.checked_area;
      EXPECT_LE(outside, 1e-3 * leaf * leaf)
          << name << ": the measured reflection " << scene.spheres[size_t(c.sphere)].name << " in "
          << format_reflection_string(scene, node.string) << " has " << outside / (leaf * leaf)
          << " output pixels outside the sampled leaves (of " << c.region.area() / (leaf * leaf) << ")";
    }
    // Every candidate measured, and none traced that was not before.
    EXPECT_LE(measured.size(), traced.size()) << name;
  }
}

TEST(MeasuredChildren, LieInTheLeavesTheEstimatesSample) {
  Totals t;
  check_scene(load_scene_file(test::source_path("samples/molecule.json")).scene, kMeasureBelowPixels, 60, t, "molecule");
  check_scene(load_scene_file(test::source_path("samples/kaleidoscope.json")).scene, kMeasureBelowPixels, 40, t,
              "kaleidoscope");
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    RandomSceneOptions o;
    o.spheres = 12;
    o.max_depth = 2;
    o.width = o.height = 256;
    o.orthographic = seed % 3 == 0;
    check_scene(random_scene(900 + seed, o), kMeasureBelowPixels, 40, t, "random " + std::to_string(900 + seed));
    check_scene(test::tight_cluster(0.01 * double(seed), 700 + seed, 200), kMeasureBelowPixels, 40, t,
                "tight cluster " + std::to_string(seed));
  }
  std::printf("[ measured ] %zu nodes, %zu reflections measured (%.1f output pixels, %.4f of them outside "
              "the sampled leaves)\n",
              t.nodes, t.measured, t.measured_area, t.outside_area);
  // The rule must take effect, or the check proves nothing.
  EXPECT_GT(t.measured, 200u);
}

}  // namespace
}  // namespace catoptric
