// region/pixel_field_mean.hpp: a pixel's colour from a smooth field, against the field's mean
// over the covered part of the pixel by dense sampling (400 x 400 points), on the cases where the
// pixel's centre is wrong: a sphere's limb (a square-root fall-off) and a highlight narrower
// than the pixel, a pixel covered whole and one covered in part.
#include <gtest/gtest.h>

#include <cmath>

#include "region/pixel_field_mean.hpp"
#include "region/region.hpp"

namespace catoptric {
namespace {

// 8 x 8 pixels over [-1, 1]^2: pixel side 0.25. Pixel (3, 3) covers x, y in [-0.25, 0].
const PixelGrid kPixels(8, 8, 1.0, 1.0);
constexpr int kCol = 3, kRow = 4;  // rows from the top: row 4 covers y in [-0.25, 0]

double dense_mean(const std::function<double(Vec2)>& f, const std::function<bool(Vec2)>& in) {
  const int n = 400;
  double sum = 0;
  int used = 0;
  for (int b = 0; b < n; ++b)
    for (int a = 0; a < n; ++a) {
      const Vec2 p{kPixels.x_at(kCol + (a + 0.5) / n - 0.5), kPixels.y_at(kRow + (b + 0.5) / n - 0.5)};
      if (in(p)) sum += f(p), ++used;
    }
  return sum / used;
}

FieldAt grey(const std::function<double(Vec2)>& f) {
  return [f](Vec2 p, Rgb& c) {
    c = Rgb(f(p));
    return true;
  };
}

TEST(PixelFieldMean, PixelIsTheOneTheTestsMean) {
  EXPECT_NEAR(kPixels.x_at(kCol), -0.125, 1e-15);
  EXPECT_NEAR(kPixels.y_at(kRow), -0.125, 1e-15);
}

// A limb: a square root rising from 0 at the pixel's left edge to 1 at its right (a phong field
// at a sphere's rim, seen across one pixel), the pixel covered whole. The centre's value (0.707)
// is 10/255 above the pixel's mean (2/3); the 4 x 4 midpoint rule is within 2/255 of it (its
// first column's cell holds the root's steep start).
TEST(PixelFieldMean, LimbCoveredWholeIsTheMeanNotTheCentre) {
  const auto f = [](Vec2 p) { return std::sqrt(std::max(0.0, (p.x + 0.25) / 0.25)); };
  const double exact = dense_mean(f, [](Vec2) { return true; });
  Rgb got;
  ASSERT_TRUE(pixel_field_mean(grey(f), kPixels, kCol, kRow, true, nullptr, got));
  EXPECT_NEAR(got.x, exact, 2.0 / 255) << "exact " << exact;
  EXPECT_GT(std::fabs(f({kPixels.x_at(kCol), 0}) - exact), 8.0 / 255);  // the centre's error
}

// A highlight a fifth of the pixel wide, off the centre: the 2 x 2 points differ, so the mean
// is taken on 4 x 4. The centre sees the peak's flank, far above the pixel's mean.
TEST(PixelFieldMean, NarrowHighlightIsAveraged) {
  const Vec2 peak{-0.1, -0.1};
  const auto f = [&](Vec2 p) {
    const Vec2 d = (p - peak) / 0.05;
    return 0.2 + 0.8 * std::exp(-dot(d, d));
  };
  const double exact = dense_mean(f, [](Vec2) { return true; });
  Rgb got;
  ASSERT_TRUE(pixel_field_mean(grey(f), kPixels, kCol, kRow, true, nullptr, got));
  EXPECT_NEAR(got.x, exact, 6.0 / 255) << "exact " << exact;
  EXPECT_GT(std::fabs(f({kPixels.x_at(kCol), kPixels.y_at(kRow)}) - exact), 4 * std::fabs(got.x - exact));
}

// A smooth field without features takes only the four points and is exact for a linear one.
TEST(PixelFieldMean, LinearFieldTakesFourPoints) {
  int calls = 0;
  const FieldAt f = [&](Vec2 p, Rgb& c) {
    ++calls;
    c = Rgb(0.5 + 0.01 * p.x - 0.005 * p.y);
    return true;
  };
  Rgb got;
  ASSERT_TRUE(pixel_field_mean(f, kPixels, kCol, kRow, true, nullptr, got));
  EXPECT_EQ(calls, 4);
  EXPECT_NEAR(got.x, 0.5 + 0.01 * -0.125 - 0.005 * -0.125, 1e-15);
}

// Covered in part: the left 30% of the pixel lies in the region, with a field steep in x. The
// mean over that part, not the centre (outside it) or the whole pixel.
TEST(PixelFieldMean, PartlyCoveredPixelTakesItsPart) {
  const Grid grid(1.0);
  const double x1 = -0.25 + 0.3 * 0.25;
  const Region region = Region::rectangle(grid, -1, -1, x1, 1);
  const RegionLocator locator(region, kPixels.pixel_size());
  const auto f = [](Vec2 p) { return std::clamp(4 * (p.x + 0.25), 0.0, 1.0); };
  const double exact = dense_mean(f, [&](Vec2 p) { return p.x < x1; });
  const double whole = dense_mean(f, [](Vec2) { return true; });
  Rgb got;
  ASSERT_TRUE(pixel_field_mean(grey(f), kPixels, kCol, kRow, false, &locator, got));
  // The 4 x 4 points in the part sit in its first column: within 1/8 px of where the part's
  // mean is taken, times the gradient (4 per unit, 1 per pixel).
  EXPECT_NEAR(got.x, exact, 0.125 * 1.0) << "exact " << exact;
  EXPECT_GT(std::fabs(whole - exact), 3 * std::fabs(got.x - exact));
}

// A sliver between the 4 x 4 points: the centroid of its 8 x 8 points.
TEST(PixelFieldMean, SliverTakesTheCentroidOfItsFinePoints) {
  const Grid grid(1.0);
  const double x0 = -0.25 + 0.02 * 0.25, x1 = -0.25 + 0.10 * 0.25;  // left of the 4 x 4 points' first column (0.125)
  const Region region = Region::rectangle(grid, x0, -1, x1, 1);
  const RegionLocator locator(region, kPixels.pixel_size());
  const auto f = [](Vec2 p) { return p.x; };
  Rgb got;
  ASSERT_TRUE(pixel_field_mean(grey(f), kPixels, kCol, kRow, false, &locator, got));
  EXPECT_NEAR(got.x, kPixels.x_at(kCol + (0.5 / 8) - 0.5), 1e-12);  // the one 8 x 8 column inside
}

// Where the field is defined nowhere the pixel's points reach, the caller keeps its own rule.
TEST(PixelFieldMean, UndefinedFieldReportsFalse) {
  const FieldAt none = [](Vec2, Rgb&) { return false; };
  Rgb got;
  EXPECT_FALSE(pixel_field_mean(none, kPixels, kCol, kRow, true, nullptr, got));
}

}  // namespace
}  // namespace catoptric
