// region_coverage against independent arithmetic: a rectangle's per-pixel fractions by hand,
// and a disc's summed coverage against its area.
#include <gtest/gtest.h>

#include <cmath>

#include "region/region_coverage.hpp"

namespace catoptric {
namespace {

TEST(RegionCoverage, RectangleFractionsByHand) {
  const PixelGrid grid(10, 10, 1.0, 1.0);  // pixel side 0.2, column i covers x in [-1 + 0.2i, ...)
  const Grid g(1.0);
  // x from column 2.5 to column 5 (x = -0.5 .. 0), y from row 1 to row 3.25 (y = 0.8 .. 0.35).
  const Region r = Region::rectangle(g, -0.5, 0.35, 0.0, 0.8);
  const PixelBox box = region_pixel_box(r, grid);
  std::vector<float> cov;
  region_coverage(r, grid, box, cov);
  auto at = [&](int i, int j) { return cov[size_t(j - box.y0) * box.width() + (i - box.x0)]; };
  EXPECT_NEAR(at(2, 1), 0.5, 1e-6);   // half a column wide, full row
  EXPECT_NEAR(at(3, 2), 1.0, 1e-6);
  EXPECT_NEAR(at(4, 3), 0.25, 1e-6);  // full column, quarter row
  EXPECT_NEAR(at(2, 3), 0.125, 1e-6);
  double sum = 0;
  for (float c : cov) sum += c;
  EXPECT_NEAR(sum, 2.5 * 2.25, 1e-5);
}

TEST(RegionCoverage, DiscAreaAndClipping) {
  const PixelGrid grid(64, 64, 1.0, 1.0);
  const Grid g(1.0);
  Polygon disc;
  for (int k = 0; k < 2000; ++k) {
    const double a = 2 * M_PI * k / 2000;
    disc.push_back({0.9 + 0.5 * std::cos(a), 0.5 * std::sin(a)});  // half outside on the right
  }
  const Region r = Region::from_loops(g, {disc});
  const PixelBox box = region_pixel_box(r, grid);
  EXPECT_EQ(box.x1, 64);
  std::vector<float> cov;
  region_coverage(r, grid, box, cov);
  double sum = 0;
  for (float c : cov) sum += c;
  const double px = grid.pixel_size();
  const Region inside = r.intersect(Region::rectangle(g, -1, -1, 1, 1));
  EXPECT_NEAR(sum * px * px, inside.area(), 1e-4 * inside.area());
}

}  // namespace
}  // namespace catoptric
