// region_coverage against independent arithmetic: a rectangle's per-pixel fractions by hand,
// and a clipped disc pixel by pixel against the exact area of the polygon inside each pixel,
// computed here (Sutherland-Hodgman clipping and the shoelace formula; not Region::area).
#include <gtest/gtest.h>

#include <cmath>

#include "exact_area.hpp"
#include "region/region_coverage.hpp"

namespace catoptric {
namespace {

using test::area_in_box;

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
  ASSERT_EQ(cov.size(), box.size());
  const double px = grid.pixel_size();
  double sum = 0, worst = 0;
  for (int j = box.y0; j < box.y1; ++j)
    for (int i = box.x0; i < box.x1; ++i) {
      // Pixel (i, j) covers x in [-1 + i px, ...), y downwards from 1 - j px.
      const double x0 = -1 + i * px, y1 = 1 - j * px;
      const double exact = area_in_box(disc, x0, y1 - px, x0 + px, y1) / (px * px);
      const float c = cov[size_t(j - box.y0) * box.width() + (i - box.x0)];
      worst = std::max(worst, std::abs(c - exact));
      sum += c;
    }
  EXPECT_LT(worst, 1e-5);  // float coverage, the region's integer grid
  // The disc without the cap beyond x = 1, 0.1 from its centre (the 2000-gon's area is within
  // 2e-6 of the disc's).
  const double inside = area_in_box(disc, -1, -1, 1, 1);
  EXPECT_NEAR(sum * px * px, inside, 1e-6 * inside);
  const double cap = 0.25 * std::acos(0.1 / 0.5) - 0.1 * std::sqrt(0.25 - 0.01);
  EXPECT_NEAR(inside, M_PI * 0.25 - cap, 1e-5);
}

}  // namespace
}  // namespace catoptric
