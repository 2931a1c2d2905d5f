// The nested sample grids of the limb estimates (methods/shared/nested_samples.hpp), checked
// against what they promise: one point per stratum, each level inside the next, a zero mean
// offset (a linear field averaged exactly), and the points kept apart.
#include "methods/shared/nested_samples.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

namespace catoptric {
namespace {

std::vector<int> levels_of(int coarsest, int finest) {
  std::vector<int> out;
  for (int m = coarsest; m <= finest; m *= 2) out.push_back(m);
  return out;
}

TEST(NestedSampleGrid, EveryLevelHasOnePointPerStratumAndLiesInTheNext) {
  for (int coarsest : {2, 4, 6, 8, 16}) {
    const NestedSampleGrid g(coarsest, 16);
    ASSERT_TRUE(g.nested());
    const std::vector<int> levels = levels_of(coarsest, g.finest());
    ASSERT_GE(levels.size(), 2u) << coarsest;
    std::set<int> finer;  // the cells of the level above
    for (auto it = levels.rbegin(); it != levels.rend(); ++it) {
      const int m = *it;
      std::set<int> cells;
      double mean_du = 0, mean_dv = 0;
      for (int j = 0; j < m; ++j)
        for (int i = 0; i < m; ++i) {
          const SamplePoint p = g.point(m, i, j);
          // In its own stratum (strictly: a point on a stratum's edge would count twice).
          EXPECT_GT(p.u * m, i) << coarsest << " " << m;
          EXPECT_LT(p.u * m, i + 1) << coarsest << " " << m;
          EXPECT_GT(p.v * m, j) << coarsest << " " << m;
          EXPECT_LT(p.v * m, j + 1) << coarsest << " " << m;
          // At the centre of its cell of the finest grid.
          const int f = g.finest(), ci = p.cell % f, cj = p.cell / f;
          EXPECT_DOUBLE_EQ(p.u, (ci + 0.5) / f);
          EXPECT_DOUBLE_EQ(p.v, (cj + 0.5) / f);
          cells.insert(p.cell);
          mean_du += p.u - (i + 0.5) / m, mean_dv += p.v - (j + 0.5) / m;
        }
      EXPECT_EQ(cells.size(), size_t(m) * size_t(m));
      EXPECT_NEAR(mean_du, 0, 1e-12) << coarsest << " " << m;
      EXPECT_NEAR(mean_dv, 0, 1e-12) << coarsest << " " << m;
      for (int c : cells)
        if (!finer.empty()) {
          EXPECT_TRUE(finer.count(c)) << coarsest << " " << m << " cell " << c;
        }
      finer = cells;
    }
  }
}

TEST(NestedSampleGrid, AveragesALinearFieldExactly) {
  const NestedSampleGrid g(4, 16);
  for (int m : {4, 8, 16}) {
    double sum = 0;
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        const SamplePoint p = g.point(m, i, j);
        sum += 3 * p.u - 7 * p.v + 1;
      }
    EXPECT_NEAR(sum / (m * m), 3 * 0.5 - 7 * 0.5 + 1, 1e-12) << m;
  }
}

TEST(NestedSampleGrid, KeepsThePointsApart) {
  // Centred grids keep their points one stratum apart; the nested 4 x 4 is a rotated grid.
  const NestedSampleGrid g(4, 16);
  for (int m : {4, 8}) {
    double nearest = INFINITY;
    for (int a = 0; a < m * m; ++a)
      for (int b = a + 1; b < m * m; ++b) {
        const SamplePoint p = g.point(m, a % m, a / m), q = g.point(m, b % m, b / m);
        nearest = std::min(nearest, std::hypot(p.u - q.u, p.v - q.v) * m);
      }
    EXPECT_GT(nearest, 0.7) << m;
  }
}

TEST(NestedSampleGrid, AnOddCoarsestLevelGetsCentredGridsAndKeepsNothing) {
  const NestedSampleGrid g(3, 16);
  EXPECT_FALSE(g.nested());
  EXPECT_EQ(g.finest(), 12);
  const SamplePoint p = g.point(6, 1, 4);
  EXPECT_EQ(p.cell, -1);
  EXPECT_DOUBLE_EQ(p.u, 1.5 / 6);
  EXPECT_DOUBLE_EQ(p.v, 4.5 / 6);
}

TEST(NestedSampleGrid, FinestFollowsTheRefinementOfTheLimbEstimates) {
  // Refined once always, then while the last level is at most most / 2.
  EXPECT_EQ(NestedSampleGrid(4, 16).finest(), 16);
  EXPECT_EQ(NestedSampleGrid(6, 16).finest(), 12);
  EXPECT_EQ(NestedSampleGrid(16, 16).finest(), 32);
  EXPECT_EQ(NestedSampleGrid(2, 16).finest(), 16);
}

}  // namespace
}  // namespace catoptric
