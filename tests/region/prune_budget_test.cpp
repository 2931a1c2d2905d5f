// The pixel budget (region/prune_budget.hpp) against a brute-force count on the same pixels: the
// output's rectangles from the image's corner. What it lets go never sums to more than the
// budget in a pixel, and what it refuses would have taken some pixel over.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <utility>

#include "region/prune_budget.hpp"

namespace catoptric {
namespace {

// The share of pixel (i, j) a region of `area` in `box` can cover, by the pixel's own corners.
double share_of_pixel(const BBox2& box, double area, Vec2 pixel, Vec2 origin, long i, long j) {
  const double px0 = origin.x + double(i) * pixel.x, py0 = origin.y + double(j) * pixel.y;
  const double wx = std::min(box.x1, px0 + pixel.x) - std::max(box.x0, px0);
  const double wy = std::min(box.y1, py0 + pixel.y) - std::max(box.y0, py0);
  return std::min(area, std::max(0.0, wx) * std::max(0.0, wy)) / (pixel.x * pixel.y);
}

TEST(PruneBudget, NoPixelCollectsMoreThanTheBudgetAndARefusalWouldHaveExceededIt) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 40; ++trial) {
    // Rectangular pixels (a size not of the scene's aspect) on a grid from an odd corner.
    const Vec2 pixel{0.01 * (0.9 + 0.2 * u(rng)), 0.01 * (0.9 + 0.2 * u(rng))};
    const Vec2 origin{-0.37 - u(rng) * 0.01, -0.29 - u(rng) * 0.01};
    const double budget = 2.0 / 255;
    PruneBudget b(pixel, origin, budget);
    std::map<std::pair<long, long>, double> used;
    size_t kept = 0, refused = 0;
    for (int k = 0; k < 400; ++k) {
      const double x = -0.1 + 0.05 * u(rng), y = -0.1 + 0.05 * u(rng);
      const double w = pixel.x * 2 * u(rng), h = pixel.y * 2 * u(rng);
      const BBox2 box{x, y, x + w, y + h};
      const double area = w * h * u(rng), bound = 0.05 * u(rng);
      const long i0 = long(std::floor((box.x0 - origin.x) / pixel.x)) - 1,
                 i1 = long(std::floor((box.x1 - origin.x) / pixel.x)) + 1;
      const long j0 = long(std::floor((box.y0 - origin.y) / pixel.y)) - 1,
                 j1 = long(std::floor((box.y1 - origin.y) / pixel.y)) + 1;
      bool fits = true;
      for (long i = i0; i <= i1; ++i)
        for (long j = j0; j <= j1; ++j)
          fits = fits && used[{i, j}] + bound * share_of_pixel(box, area, pixel, origin, i, j) <=
                             budget * (1 + 1e-12);
      const bool left_out = b.try_leave_out(box, area, bound);
      if (left_out) {
        ++kept;
        for (long i = i0; i <= i1; ++i)
          for (long j = j0; j <= j1; ++j)
            used[{i, j}] += bound * share_of_pixel(box, area, pixel, origin, i, j);
      } else {
        ++refused;
        EXPECT_FALSE(fits) << "refused although every pixel had room, trial " << trial
                           << ", region " << k;
      }
    }
    double most = 0;
    for (const auto& [ij, v] : used) most = std::max(most, v);
    EXPECT_LE(most, budget * (1 + 1e-9)) << "trial " << trial;
    EXPECT_NEAR(b.most_charged(), most, 1e-12);
    EXPECT_GT(kept, 10u);
    EXPECT_GT(refused, 10u);
  }
}

}  // namespace
}  // namespace catoptric
