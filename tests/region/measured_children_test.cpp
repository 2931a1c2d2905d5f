// Reflections measured instead of traced (child_regions' measured_leaves, docs/ctm.md): a
// candidate the cell search sees in at most a few leaves is not traced, and its region is
// claimed to lie in the leaves it was seen in and the unresolved ones, which the caller
// samples. Checked against the same candidates traced: every traced region of a measured
// candidate lies in those leaves (within the tracer's tolerance), and the candidates that are
// still traced come out exactly as before; and the leaves are the output pixels' squares. On
// the molecule's nodes of levels 0 and 1, random scenes and tight clusters.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "methods/ctm/ctm_build.hpp"
#include "region/reflection_children.hpp"
#include "region/zoom_family.hpp"
#include "scene/random_scene.hpp"
#include "scene/scene_load.hpp"
#include "scene/sphere_bvh.hpp"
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
                                                          bounds, all.min_contribution, tol, Vec2(leaf), &traced_stats);
    const std::vector<ChildRegion> measured =
        child_regions(scene, cam, node.string, node.visible, node.weight, remaining, bounds, all.min_contribution, tol,
                      Vec2(leaf), &measured_stats, kDefaultLatticeCells, nullptr, k);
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

// The search's open leaves that child_regions does not hand on (every candidate unresolved in
// them was built): sampled 16 x 16 where the node's region is, each mirror ray's nearest sphere
// (among all but the mirror) is a built child, or none, or one whose whole subtree is under
// the contribution bound (never a candidate): so the leaf's estimate could show nothing else.
TEST(MeasuredChildren, LeavesNotHandedOnShowOnlyBuiltChildren) {
  size_t leaves = 0, samples = 0, nodes = 0;
  const auto check = [&](const Scene& scene, const std::string& name, size_t max_nodes) {
    CtmOptions o;
    o.max_depth = std::min(scene.max_depth, 3);
    const CtmResult forest = ctm_build(scene, o);
    const Camera cam(scene);
    const ContributionBounds bounds(scene, o.max_depth);
    const SphereBvh bvh(scene.spheres);
    size_t done = 0;
    for (const CtmNode& node : forest.nodes) {
      if (node.estimate || node.level >= o.max_depth - 1 || done >= max_nodes) continue;
      ++done, ++nodes;
      const int remaining = o.max_depth - node.level - 1;
      ChildRegionStats st;
      const std::vector<ChildRegion> built = child_regions(scene, cam, node.string, node.visible, node.weight,
                                                           remaining, bounds, o.min_contribution, forest.tol, Vec2(4 * forest.tol), &st,
                                                           kDefaultLatticeCells, &bvh, kMeasureBelowPixels);
      std::vector<bool> is_built(scene.spheres.size(), false);
      for (const ChildRegion& c : built) is_built[size_t(c.sphere)] = true;
      const double w = node.weight * scene.spheres[size_t(node.string[0])].reflectance;
      for (const Box2& b : st.built_leaves) {
        ++leaves;
        for (int j = 0; j < 16; ++j)
          for (int i = 0; i < 16; ++i) {
            const Vec2 p{b.lo.x + (i + 0.5) / 16 * (b.hi.x - b.lo.x), b.lo.y + (j + 0.5) / 16 * (b.hi.y - b.lo.y)};
            Ray m;
            if (!node.visible.contains(p) || !forced_mirror_ray(scene, cam, node.string, p, m)) continue;
            ++samples;
            const Hit h = bvh.nearest(m, node.string[0]);
            if (h.sphere < 0 || is_built[size_t(h.sphere)]) continue;
            const Rgb cb = bounds.child_bound(h.sphere, w, remaining);
            const double bound = std::max({cb.x, cb.y, cb.z});
            EXPECT_LT(bound, o.min_contribution)
                << name << ": a sample of a leaf not handed on, in " << format_reflection_string(scene, node.string)
                << ", reflects " << scene.spheres[size_t(h.sphere)].name << ", which was not built";
          }
      }
    }
  };
  check(load_scene_file(test::source_path("samples/five-balls.json")).scene, "five-balls", 60);
  check(load_scene_file(test::source_path("samples/kaleidoscope.json")).scene, "kaleidoscope", 60);
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    RandomSceneOptions ro;
    ro.spheres = 10;
    ro.max_depth = 3;
    ro.width = ro.height = 200;
    check(random_scene(940 + seed, ro), "random " + std::to_string(940 + seed), 40);
    check(test::tight_cluster(0.01 * double(seed), 740 + seed, 200), "tight cluster " + std::to_string(seed), 40);
  }
  std::printf("[ not handed on ] %zu nodes, %zu leaves, %zu samples in their nodes' regions\n", nodes, leaves, samples);
  EXPECT_GT(leaves, 100u);  // the rule must take effect, or the check proves nothing
}

}  // namespace
}  // namespace catoptric
