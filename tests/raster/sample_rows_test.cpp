// The sample rows of the exact phong field (raster/sample_rows.hpp) against a brute-force
// winding number, and pixel_mean against fields integrated in closed form or densely.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

#include "raster/sample_rows.hpp"

namespace catoptric::raster {
namespace {

using forest::Colour;
using forest::Point;
using Polygon = std::vector<Point>;  // closed: the last point repeats the first

// The winding number of the closed polylines about p, by signed crossings of the ray to +x.
int winding(const std::vector<Polygon>& loops, Point p) {
  int w = 0;
  for (const Polygon& l : loops)
    for (size_t i = 0; i + 1 < l.size(); ++i) {
      const Point a = l[i], b = l[i + 1];
      if ((a.y <= p.y) == (b.y <= p.y)) continue;
      const double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (x > p.x) w += b.y > a.y ? 1 : -1;
    }
  return w;
}

// A random star-shaped loop about (cx, cy), counter-clockwise when `sign` is 1.
Polygon star(std::mt19937& rng, double cx, double cy, double r, int n, int sign) {
  std::uniform_real_distribution<double> u(0.35, 1.0);
  Polygon l;
  for (int i = 0; i < n; ++i) {
    const double t = sign * 2 * M_PI * i / n, k = r * u(rng);
    l.push_back({cx + k * std::cos(t), cy + k * std::sin(t)});
  }
  l.push_back(l.front());
  return l;
}

bool inside_pieces(const std::vector<SampleRows::Piece>& pieces, double y, double x) {
  for (const SampleRows::Piece& p : pieces)
    if (p.y == y && p.x0 < x && x < p.x1) return true;
  return false;
}

// Every pixel's intervals hold exactly the points of its sample rows whose winding is not 0
// (random points, away from the crossings by more than rounding), whether the pixels are asked
// in the sweep's order or at random (the cursors start their rows again).
TEST(SampleRows, IntervalsAreTheNonzeroPointsOfTheRows) {
  std::mt19937 rng(7);
  const int rows = 14, cols = 24;
  size_t points = 0, inside = 0;
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<Polygon> loops;
    loops.push_back(star(rng, 12.3, 7.1, 9, 5 + trial % 40, 1));
    if (trial % 2) loops.push_back(star(rng, 11.8, 6.6, 3, 7, -1));           // a hole
    if (trial % 3 == 0) loops.push_back(star(rng, 15, 9, 4, 9, 1));           // winding 2 where it overlaps
    if (trial % 5 == 0) loops.push_back({{3, 2.01}, {3.4, 2.02}, {3.2, 11.9}, {3, 2.01}});  // a thin spike
    SampleRows sr;
    sr.begin(rows);
    for (const Polygon& l : loops) sr.add_polyline(l);
    sr.finish();
    std::vector<std::pair<int, int>> order;
    for (int r = 0; r < rows; ++r)
      for (int c = -1; c <= cols; ++c) order.push_back({r, c});
    if (trial % 4 == 3) std::shuffle(order.begin(), order.end(), rng);
    std::vector<SampleRows::Piece> pieces;
    std::uniform_real_distribution<double> u(0, 1);
    for (auto [r, c] : order) {
      sr.pieces(r, c, pieces);
      for (const SampleRows::Piece& p : pieces) {
        ASSERT_LE(c, p.x0);
        ASSERT_LT(p.x0, p.x1);
        ASSERT_LE(p.x1, c + 1);
      }
      for (int k = 0; k < kSampleSub; ++k)
        for (int j = 0; j < 20; ++j) {
          const double y = r + (k + 0.5) / kSampleSub, x = c + u(rng);
          bool near_crossing = false;
          for (const SampleRows::Piece& p : pieces)
            near_crossing = near_crossing || (p.y == y && (std::abs(p.x0 - x) < 1e-9 || std::abs(p.x1 - x) < 1e-9));
          if (near_crossing) continue;
          const bool expected = winding(loops, {x, y}) != 0;
          ASSERT_EQ(inside_pieces(pieces, y, x), expected) << "trial " << trial << " at " << x << ", " << y;
          ++points, inside += expected;
        }
    }
  }
  EXPECT_GT(inside, points / 10);  // the test sees the regions
  EXPECT_GT(points - inside, points / 10);
}

// Lines outside the band's rows, and horizontal ones, cross nothing; a vertex on a sample row
// is crossed once (the rows' half-open rule), so a diamond whose corners lie on sample rows has
// one interval on each of the rows it spans.
TEST(SampleRows, VerticesOnSampleRowsCountOnce) {
  SampleRows sr;
  sr.begin(2);
  const double y0 = 0.5 / kSampleSub, y1 = 1 + 0.5 / kSampleSub, ym = 0.5 * (y0 + y1);
  sr.add_polyline({{0.5, y0}, {0.9, ym}, {0.5, y1}, {0.1, ym}, {0.5, y0}});
  sr.add_polyline({{-5, -3}, {5, -3}, {5, -1}, {-5, -1}, {-5, -3}});  // above the band
  // What a damaged forest file may hold: not finite, or far out (no crossing, no overflow).
  sr.add_line({NAN, 0.3}, {0.5, 0.9});
  sr.add_line({0.2, -INFINITY}, {0.5, 0.9});
  sr.add_line({0.95, -1e300}, {0.95, 1e300});
  sr.add_line({0.95, 1e300}, {0.95, -1e300});
  sr.finish();
  std::vector<SampleRows::Piece> pieces;
  sr.pieces(0, 0, pieces);
  // Rows 1 .. kSampleSub - 1 of pixel row 0 cut the diamond; row 0 only touches its top corner.
  // (The line from -1e300 to 1e300 at x = 0.95 and its way back cancel: every row crosses both
  // at one point, an empty interval.)
  ASSERT_EQ(pieces.size(), size_t(kSampleSub - 1));
  for (const SampleRows::Piece& p : pieces) {
    const double half = 0.4 * (1 - std::abs(p.y - ym) / (ym - y0));
    EXPECT_NEAR(p.x0, 0.5 - half, 1e-12);
    EXPECT_NEAR(p.x1, 0.5 + half, 1e-12);
  }
}

std::vector<SampleRows::Piece> pieces_of(const Polygon& loop, int row, int col) {
  SampleRows sr;
  sr.begin(row + 1);
  sr.add_polyline(loop);
  sr.finish();
  std::vector<SampleRows::Piece> pieces;
  sr.pieces(row, col, pieces);
  return pieces;
}

Colour grey(double v) { return {v, v, v}; }

// A wholly covered pixel of a quadratic field takes 5 values and is exact; one of a field
// with a sharp peak fails the check and is integrated along its rows.
TEST(PixelMean, WholePixelsOfQuadraticFieldsAreExactFromFiveValues) {
  const Polygon square{{-3, -3}, {9, -3}, {9, 9}, {-3, 9}, {-3, -3}};
  const auto pieces = pieces_of(square, 2, 4);
  int calls = 0;
  // Mean over [4, 5] x [2, 3] of 0.001 (x^2 + 3 x y - y^2) + 0.01 x, in closed form.
  auto quad = [](double x, double y) { return 0.001 * (x * x + 3 * x * y - y * y) + 0.01 * x; };
  const double mx2 = (125.0 - 64) / 3, my2 = (27.0 - 8) / 3, mxy = 4.5 * 2.5;
  const double exact = 0.001 * (mx2 + 3 * mxy - my2) + 0.01 * 4.5;
  const Colour m = pixel_mean(pieces, 2, 4, [&](double x, double y) { return ++calls, grey(quad(x, y)); });
  EXPECT_EQ(calls, 5);
  EXPECT_NEAR(m.r, exact, 1e-14);
  // Highlights at (4.3, 2.6), Gaussians of width s, whose means are 2 pi s^2 (the pixel holds
  // all but 1e-9 of them). One of 0.12 px fails the check and is integrated along the rows;
  // one of 0.05 px falls between the five points and is missed, which costs its pixel at most
  // its whole mean, 2 pi 0.05^2 = 4.0/255 (the tolerance pixel_mean states).
  for (double width : {0.12, 0.05}) {
    calls = 0;
    auto peak = [&](double x, double y) { return std::exp(-(std::pow(x - 4.3, 2) + std::pow(y - 2.6, 2)) / (2 * width * width)); };
    const Colour h = pixel_mean(pieces, 2, 4, [&](double x, double y) { return ++calls, grey(peak(x, y)); });
    const double mean = 2 * M_PI * width * width;
    if (width > 0.1) {
      EXPECT_GT(calls, 5);
      EXPECT_NEAR(h.r, mean, 0.05 * mean);
    } else {
      EXPECT_EQ(calls, 5);
      EXPECT_LE(std::abs(h.r - mean), 4.01 / 255);
    }
  }
}

// A partly covered pixel: the mean over its part only, against a dense integration of the
// part (1000 x 1000 points) for a field that falls off like a square root towards a limb
// inside the pixel, as a small ball's does; and a band 0.02 px wide, thinner than the sample
// points' spacing, gets its own field, not the pixel's.
TEST(PixelMean, PartsOfPixelsAgainstDenseIntegration) {
  // Disc of radius 0.8 about (0.1, 0.2) cutting pixel (0, 0); field sqrt(1 - (d / 0.8)^2).
  Polygon disc;
  for (int i = 0; i <= 400; ++i) {
    const double t = 2 * M_PI * i / 400;
    disc.push_back({0.1 + 0.8 * std::cos(t), 0.2 + 0.8 * std::sin(t)});
  }
  disc.back() = disc.front();
  auto limb = [](double x, double y) {
    const double d = std::hypot(x - 0.1, y - 0.2) / 0.8;
    return d < 1 ? std::sqrt(1 - d * d) : 0.0;
  };
  const Polygon band{{0.0, 0.55}, {0.45, 1.0}, {0.42, 1.0}, {0.0, 0.58}, {0.0, 0.55}};  // off the centre
  auto ramp = [](double x, double y) { return 0.2 + 0.5 * (x - y) + std::sin(9 * x); };
  for (int which = 0; which < 2; ++which) {
    const Polygon& loop = which == 0 ? disc : band;
    auto field = [&](double x, double y) { return which == 0 ? limb(x, y) : ramp(x, y); };
    double sum = 0, area = 0;
    const int n = 1000;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const Point p{(j + 0.5) / n, (i + 0.5) / n};
        if (winding({loop}, p) != 0) sum += field(p.x, p.y), area += 1;
      }
    const double dense = sum / area;
    const Colour m = pixel_mean(pieces_of(loop, 0, 0), 0, 0, [&](double x, double y) { return grey(field(x, y)); });
    EXPECT_NEAR(m.r, dense, 1.0 / 255) << (which == 0 ? "limb" : "band");
    // The pixel centre's value, which a sample at fixed points would give the band, is far off.
    if (which == 1) {
      EXPECT_GT(std::abs(field(0.5, 0.5) - dense), 0.1);
    }
  }
}

}  // namespace
}  // namespace catoptric::raster
