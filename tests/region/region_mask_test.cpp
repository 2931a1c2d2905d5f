// RegionMask (region/region_mask.hpp) against brute force: a box that holds a point of the region
// must be reported as meeting it, on random polygons, discs with holes, thin slivers, regions far
// larger than the mask's box and regions partly outside it; boxes of up to 10 cells (over
// RegionMask::kExactRows rows they are judged by the blocks).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "region/region_mask.hpp"
#include "test_support.hpp"

namespace catoptric {
namespace {

using test::disc;

TEST(RegionMask, NeverMissesABoxThatHoldsAPointOfTheRegion) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  const Grid grid(1.0);
  int checked = 0, inside_boxes = 0, rejected = 0;
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<Polygon> loops;
    const int kind = trial % 5;
    if (kind == 0) {  // a random star-shaped polygon
      Polygon p;
      const Vec2 c{0.3 + 0.4 * u(rng), 0.3 + 0.4 * u(rng)};
      for (int i = 0; i < 12; ++i) {
        const double a = 2 * std::acos(-1.0) * i / 12, r = 0.05 + 0.25 * u(rng);
        p.push_back(c + r * Vec2(std::cos(a), std::sin(a)));
      }
      loops.push_back(p);
    } else if (kind == 1) {  // a ring
      loops.push_back(disc({0.5, 0.5}, 0.3 * u(rng) + 0.1, 40));
      loops.push_back(disc({0.5, 0.5}, 0.05, 40, true));
    } else if (kind == 2) {  // a sliver far thinner than a cell
      const double y = 0.2 + 0.6 * u(rng);
      loops.push_back({{0.1, y}, {0.9, y + 1e-5}, {0.9, y + 2e-5}, {0.1, y + 1e-5}});
    } else if (kind == 3) {  // far larger than the box (a window inside a sphere's outline), with a hole
      loops.push_back(disc({0.5, 0.5}, 3.0, 90));
      loops.push_back(disc({0.2 + 0.6 * u(rng), 0.2 + 0.6 * u(rng)}, 0.1 + 0.1 * u(rng), 40, true));
    } else {  // partly outside the box, with edges crossing its sides
      loops.push_back(disc({1.2 * u(rng) - 0.1, 1.2 * u(rng) - 0.1}, 0.3 + 0.3 * u(rng), 50));
    }
    const Region region = Region::from_loops(grid, loops);
    const Box2 box{{0, 0}, {1, 1}};
    const double cell = 0.02 + 0.05 * u(rng);
    const RegionMask mask(region, box, cell);
    for (int q = 0; q < 300; ++q) {
      // Boxes beyond the mask's box too (from -0.2 to 1.4): wholly outside, they must be ruled
      // out; partly outside, judged by what they hold.
      const double x0 = 1.4 * u(rng) - 0.2, y0 = 1.4 * u(rng) - 0.2, s = 0.2 * u(rng) * u(rng);
      if (x0 + s < 0 || x0 > 1 || y0 + s < 0 || y0 > 1) {
        EXPECT_FALSE(mask.may_meet(x0, y0, x0 + s, y0 + s)) << "a box outside the mask's box";
        ++checked, ++rejected;
        continue;
      }
      bool holds = false;
      for (int i = 0; i <= 12 && !holds; ++i)
        for (int j = 0; j <= 12 && !holds; ++j) holds = region.contains({x0 + s * i / 12, y0 + s * j / 12});
      ++checked;
      if (holds) {
        ++inside_boxes;
        EXPECT_TRUE(mask.may_meet(x0, y0, x0 + s, y0 + s)) << "trial " << trial << " box " << x0 << " " << y0 << " " << s;
      } else if (!mask.may_meet(x0, y0, x0 + s, y0 + s)) {
        ++rejected;
      }
    }
  }
  EXPECT_GT(inside_boxes, 500);
  EXPECT_GT(rejected, 500) << "the mask must also rule boxes out, or it is of no use";
  EXPECT_EQ(checked, 100 * 300);
}

}  // namespace
}  // namespace catoptric
