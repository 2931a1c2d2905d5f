// RegionLocator (region/region_locator.hpp) against Region::contains, the oracle: random
// star-shaped polygons, rings, unions of overlapping discs (Clipper's output with several
// loops) and a sliver, queried at random points and at points just either side of an edge.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "region/region_locator.hpp"
#include "test_support.hpp"

namespace catoptric {
namespace {

using test::disc;

Region random_region(int trial, std::mt19937& rng, const Grid& grid) {
  std::uniform_real_distribution<double> u(0, 1);
  switch (trial % 4) {
    case 0: {  // a star-shaped polygon
      Polygon p;
      const Vec2 c{0.3 + 0.4 * u(rng), 0.3 + 0.4 * u(rng)};
      for (int i = 0; i < 17; ++i) {
        const double a = 2 * std::acos(-1.0) * i / 17, r = 0.05 + 0.25 * u(rng);
        p.push_back(c + r * Vec2(std::cos(a), std::sin(a)));
      }
      return Region::from_loops(grid, {p});
    }
    case 1:  // a ring
      return Region::from_loops(
          grid, {disc({0.5, 0.5}, 0.1 + 0.3 * u(rng), 50), disc({0.5, 0.5}, 0.05, 30, true)});
    case 2: {  // discs united, one cut out
      Region r(grid);
      for (int k = 0; k < 5; ++k)
        r = r.unite(Region::from_loops(
            grid, {disc({0.2 + 0.6 * u(rng), 0.2 + 0.6 * u(rng)}, 0.05 + 0.15 * u(rng), 40)}));
      return r.subtract(Region::from_loops(grid, {disc({0.5, 0.5}, 0.1, 40)}));
    }
    default: {  // a sliver thinner than a strip
      const double y = 0.2 + 0.6 * u(rng);
      return Region::from_loops(grid,
                                {{{0.1, y}, {0.9, y + 1e-4}, {0.9, y + 2e-4}, {0.1, y + 1e-4}}});
    }
  }
}

TEST(RegionLocator, AgreesWithRegionContains) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  const Grid grid(1.0);
  int inside = 0, queries = 0;
  for (int trial = 0; trial < 80; ++trial) {
    const Region region = random_region(trial, rng, grid);
    ASSERT_FALSE(region.empty());
    const RegionLocator locator(region, 0.01 + 0.1 * u(rng));
    std::vector<Vec2> points;
    for (int q = 0; q < 400; ++q) points.push_back({1.2 * u(rng) - 0.1, 1.2 * u(rng) - 0.1});
    // Beside the edges, 1e-7 either side (well clear of the fixed-point grid's step).
    for (const Polygon& loop : region.loops())
      for (size_t i = 0; i < loop.size(); i += 3) {
        const Vec2 a = loop[i], b = loop[(i + 1) % loop.size()], m = 0.5 * (a + b);
        if (length(b - a) == 0) continue;
        const Vec2 n = normalize(Vec2(a.y - b.y, b.x - a.x));
        points.push_back(m + 1e-7 * n), points.push_back(m - 1e-7 * n);
      }
    for (const Vec2& p : points) {
      const bool want = region.contains(p);
      inside += want;
      ++queries;
      EXPECT_EQ(locator.contains(p), want) << "trial " << trial << " at " << p.x << ", " << p.y;
    }
  }
  EXPECT_GT(inside, queries / 10);  // the queries are not all outside
}

// meets_edges against the exact overlap area (Clipper): where no edge meets a box, the box is
// wholly inside or wholly outside; where the overlap is partial, some edge meets it. Boxes of
// all sizes, axis-aligned edges among them (the ring's and the sliver's are not, the rectangle
// fixture's are).
TEST(RegionLocator, MeetsEdgesExactlyWhereABoxIsCut) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  const Grid grid(1.0);
  int clear = 0, cut = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const Region region = trial % 5 == 4 ? Region::rectangle(grid, 0.25, 0.3, 0.75, 0.6)
                                         : random_region(trial, rng, grid);
    const RegionLocator locator(region, 0.01 + 0.1 * u(rng));
    for (int q = 0; q < 200; ++q) {
      const double side = std::pow(10.0, -3 + 2.5 * u(rng));
      const double x = 1.2 * u(rng) - 0.1, y = 1.2 * u(rng) - 0.1;
      const BBox2 box{x, y, x + side, y + side};
      const double overlap = Region::rectangle(grid, box.x0, box.y0, box.x1, box.y1).intersect(region).area();
      const double share = overlap / (side * side);  // within 1e-8: the box is rounded to the grid
      if (!locator.meets_edges(box)) {
        ++clear;
        EXPECT_TRUE(share < 1e-7 || share > 1 - 1e-7) << trial << " " << q << ": " << share;
        EXPECT_EQ(share > 0.5, region.contains({x + side / 2, y + side / 2})) << trial << " " << q;
      } else if (share > 1e-6 && share < 1 - 1e-6) {
        ++cut;
      }
    }
  }
  EXPECT_GT(clear, 1000);  // both kinds occur
  EXPECT_GT(cut, 1000);
}

TEST(RegionLocator, EmptyRegionHoldsNothing) {
  const Grid grid(1.0);
  const RegionLocator locator(Region(grid), 0.1);
  EXPECT_FALSE(locator.contains({0.5, 0.5}));
}

}  // namespace
}  // namespace catoptric
