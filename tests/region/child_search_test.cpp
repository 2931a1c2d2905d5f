// The cell search's crowded cells (region/child_search.hpp, docs/region-culling.md "Crowded
// cells") against the search with bounds down to every leaf: sampling a crowded cell's leaves
// without bounds of their own may only add evidence and open leaves, never lose any. On the
// molecule's mirrors (whose limbs are crowded) and on random scenes of 30 spheres.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include <cmath>
#include <cstdio>
#include <random>
#include <set>
#include <tuple>

#include "contour/chain_bounds.hpp"
#include "contour/extended_chain.hpp"
#include "region/child_search.hpp"
#include "scene/random_scene.hpp"
#include "scene/scene_load.hpp"
#include "test_support.hpp"

namespace catoptric {
namespace {

bool has_evidence(const CandidateEvidence& e) { return !e.crossings.empty() || !e.inside.empty(); }

using LeafKey = std::tuple<double, double, double, double>;

std::set<LeafKey> leaf_set(const std::vector<Box2>& leaves) {
  std::set<LeafKey> out;
  for (const Box2& b : leaves) out.insert({b.lo.x, b.lo.y, b.hi.x, b.hi.y});
  return out;
}

struct Totals {
  size_t crowded_cells = 0, cone_crowded_cells = 0, cells_with = 0, cells_without = 0, evidence_with = 0, evidence_without = 0;
};

// `search(m, options...)` runs the level-1 search of mirror m over the whole image, its leaf
// one output pixel, every other sphere a candidate; `f(m, search)` for each mirror.
template <class F>
void for_each_mirror(const Scene& scene, const std::vector<int>& mirrors, F f) {
  const Camera cam(scene);
  const Box2 image{{-cam.half_width(), -cam.half_height()}, {cam.half_width(), cam.half_height()}};
  const double leaf = 2 * cam.half_height() / scene.height;
  for (int m : mirrors) {
    const ChainBounds bounds(scene, cam, {m});
    const ExtendedChain chain(scene, cam, {m});
    std::vector<int> candidates;
    for (int s = 0; s < int(scene.spheres.size()); ++s)
      if (s != m) candidates.push_back(s);
    f(m, [&](size_t crowded, const SphereBvh* spheres) {
      return search_children(bounds, chain, image, candidates, Vec2(leaf), nullptr, crowded, spheres);
    });
  }
}

// With and without crowded cells.
void compare_for(const Scene& scene, const std::vector<int>& mirrors, Totals& t) {
  for_each_mirror(scene, mirrors, [&](int m, const auto& search) {
    const ChildSearch with = search(kCrowdedCandidates, nullptr);
    const ChildSearch without = search(SIZE_MAX, nullptr);
    EXPECT_EQ(without.crowded_cells, 0u);
    t.crowded_cells += with.crowded_cells;
    t.cone_crowded_cells += with.cone_crowded_cells;
    t.cells_with += with.cells, t.cells_without += without.cells;
    std::set<int> found;
    for (const CandidateEvidence& e : with.candidates)
      if (has_evidence(e)) found.insert(e.sphere), ++t.evidence_with;
    for (const CandidateEvidence& e : without.candidates)
      if (has_evidence(e)) {
        ++t.evidence_without;
        EXPECT_TRUE(found.count(e.sphere)) << "mirror " << m << ": candidate " << e.sphere
                                           << " has evidence only with bounds at every leaf";
      }
    const std::set<LeafKey> open_with = leaf_set(with.open_leaves);
    for (const LeafKey& k : leaf_set(without.open_leaves))
      EXPECT_TRUE(open_with.count(k)) << "mirror " << m << ": an open leaf is lost";
  });
}

// The crowded leaves' samples through the spheres' boxes (search_children's `spheres`) give
// the same evidence, sample for sample, and the same open leaves as testing every candidate.
void compare_indexed(const Scene& scene, const std::vector<int>& mirrors, size_t& leaves, size_t& unlisted_leaves) {
  const SphereBvh spheres(scene.spheres);
  for_each_mirror(scene, mirrors, [&](int m, const auto& search) {
    const ChildSearch plain = search(kCrowdedCandidates, nullptr);
    const ChildSearch indexed = search(kCrowdedCandidates, &spheres);
    leaves += indexed.leaves;
    ASSERT_EQ(plain.candidates.size(), indexed.candidates.size()) << "mirror " << m;
    for (size_t i = 0; i < plain.candidates.size(); ++i) {
      const CandidateEvidence &a = plain.candidates[i], &b = indexed.candidates[i];
      EXPECT_EQ(a.sphere, b.sphere);
      EXPECT_EQ(a.crossings, b.crossings) << "mirror " << m << ", candidate " << a.sphere;
      EXPECT_EQ(a.inside, b.inside) << "mirror " << m << ", candidate " << a.sphere;
      // The points outside: the same set where the candidate has anything to trace (the
      // indexed leaves give theirs at the end, search_children's settle_missed); where it has
      // not, nothing reads them, and the indexed leaves give none.
      const auto sorted = [](std::vector<Vec2> v) {
        std::sort(v.begin(), v.end(), [](Vec2 p, Vec2 q) { return p.x < q.x || (p.x == q.x && p.y < q.y); });
        return v;
      };
      if (a.present() || !a.crossings.empty()) {
        EXPECT_EQ(sorted(a.outside), sorted(b.outside)) << "mirror " << m << ", candidate " << a.sphere;
      } else {
        EXPECT_LE(b.outside.size(), a.outside.size()) << "mirror " << m << ", candidate " << a.sphere;
      }
      EXPECT_EQ(a.unresolved, b.unresolved) << "mirror " << m << ", candidate " << a.sphere;
    }
    EXPECT_EQ(leaf_set(plain.open_leaves), leaf_set(indexed.open_leaves)) << "mirror " << m;
    EXPECT_EQ(plain.cells, indexed.cells);
    // Each open leaf's unresolved spheres: the indexed search lists the same ones, or, where
    // more than kListedOpen are, keeps their number (ChildSearch::open_unlisted).
    std::map<LeafKey, std::multiset<int>> listed;
    for (size_t i = 0; i < plain.open_leaves.size(); ++i) {
      const Box2& b = plain.open_leaves[i];
      auto& set = listed[{b.lo.x, b.lo.y, b.hi.x, b.hi.y}];
      for (size_t j = plain.open_begin[i]; j < plain.open_begin[i + 1]; ++j) set.insert(plain.open_spheres[j]);
    }
    ASSERT_EQ(indexed.open_unlisted.size(), indexed.open_leaves.size());
    for (size_t i = 0; i < indexed.open_leaves.size(); ++i) {
      const Box2& b = indexed.open_leaves[i];
      const std::multiset<int>& want = listed[{b.lo.x, b.lo.y, b.hi.x, b.hi.y}];
      const size_t n = indexed.open_begin[i + 1] - indexed.open_begin[i];
      if (indexed.open_unlisted[i] > 0) {
        unlisted_leaves++;
        EXPECT_GT(indexed.open_unlisted[i], kListedOpen);
        EXPECT_EQ(n, 0u);
        // The indexed leaf also lists what the cheap pairs decided there (none: every open
        // candidate of an indexed leaf is either hit or missed), so its number is the plain's.
        EXPECT_EQ(indexed.open_unlisted[i], want.size()) << "mirror " << m << ", open leaf " << i;
      } else {
        const std::multiset<int> got(indexed.open_spheres.begin() + long(indexed.open_begin[i]),
                                     indexed.open_spheres.begin() + long(indexed.open_begin[i + 1]));
        EXPECT_EQ(got, want) << "mirror " << m << ", open leaf " << i;
      }
    }
  });
}

// Three random scenes of 30 spheres a little apart, 256 px: where many candidates meet.
Scene crowded_random_scene(int s) {
  RandomSceneOptions o;
  o.spheres = 30;
  o.width = o.height = 256;
  o.min_gap = 0.02;
  return random_scene(uint64_t(500 + s), o);
}

TEST(ChildSearch, CrowdedLeavesThroughTheSpheresBoxesGiveTheSameEvidence) {
  size_t leaves = 0, unlisted_leaves = 0;
  compare_indexed(load_scene_file(test::source_path("samples/molecule.json")).scene, {0, 17, 40, 63, 86, 102}, leaves, unlisted_leaves);
  for (int s = 0; s < 3; ++s) compare_indexed(crowded_random_scene(s), {0, 7, 14}, leaves, unlisted_leaves);
  std::printf("  %zu leaves sampled, %zu open leaves keep only their number\n", leaves, unlisted_leaves);
  EXPECT_GT(leaves, 1000u);
  EXPECT_GT(unlisted_leaves, 0u);  // the capped lists are exercised
}

TEST(ChildSearch, CrowdedCellsLoseNoEvidenceAndNoOpenLeaf) {
  Totals t;
  const Scene molecule = load_scene_file(test::source_path("samples/molecule.json")).scene;
  compare_for(molecule, {0, 17, 40, 63, 86, 102}, t);
  const size_t molecule_crowded = t.crowded_cells;
  for (int s = 0; s < 3; ++s) compare_for(crowded_random_scene(s), {0, 7, 14}, t);
  std::printf("crowded cells %zu (by the cone alone %zu; molecule %zu); cells %zu with, %zu without; candidates with evidence %zu, %zu\n",
              t.crowded_cells, t.cone_crowded_cells, molecule_crowded, t.cells_with, t.cells_without, t.evidence_with, t.evidence_without);
  // The rule must act where it is meant to, or this test checks nothing: both the crowded
  // cells after their gap bounds and those crowded by the cone test alone (kConeCrowded).
  EXPECT_GT(molecule_crowded, 100u);
  EXPECT_GT(t.cone_crowded_cells, 100u);
  EXPECT_GE(t.evidence_with, t.evidence_without);
}

// The aligned box (aligned_search_box): it covers the box asked for, and its roots are the same
// power of two leaves on both axes, on the grid from the origin, about four across (that the
// leaves child_regions hands on are the grid's rectangles: MeasuredChildren). Leaves are
// rectangles as a picture drawn at a size not of its scene's aspect has (up to a few percent).
TEST(ChildSearch, AlignedBoxLeavesAreTheGridsRectangles) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1), size(-3, 0.3), aspect(0.97, 1.03);
  for (int t = 0; t < 2000; ++t) {
    const double side = std::pow(10.0, size(rng) - 1);
    const Vec2 leaf{side, t % 2 ? side : side * aspect(rng)};
    const Vec2 origin{u(rng), u(rng)};
    const Vec2 lo{u(rng), u(rng)};
    const Vec2 hi = lo + Vec2(std::pow(10.0, size(rng)), std::pow(10.0, size(rng)));
    const AlignedBox a = aligned_search_box({lo, hi}, origin, leaf);
    ASSERT_LE(a.box.lo.x, lo.x);
    ASSERT_LE(a.box.lo.y, lo.y);
    ASSERT_GE(a.box.hi.x, hi.x);
    ASSERT_GE(a.box.hi.y, hi.y);
    const double k = std::log2(a.root.x / leaf.x);
    ASSERT_NEAR(k, std::round(k), 1e-9);
    ASSERT_NEAR(a.root.y / leaf.y, a.root.x / leaf.x, 1e-9 * a.root.x / leaf.x);
    const double larger = std::max(hi.x - lo.x, hi.y - lo.y);
    ASSERT_GE(std::max(a.root.x, a.root.y), larger / 4 * (1 - 1e-12));
    ASSERT_TRUE(a.root == leaf || std::max(a.root.x, a.root.y) < larger / 2);
    for (double v : {(a.box.lo.x - origin.x) / a.root.x, (a.box.lo.y - origin.y) / a.root.y,
                     (a.box.hi.x - a.box.lo.x) / a.root.x, (a.box.hi.y - a.box.lo.y) / a.root.y})
      ASSERT_NEAR(v, std::round(v), 1e-6);
  }
}

}  // namespace
}  // namespace catoptric
