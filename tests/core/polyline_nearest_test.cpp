// nearest_on_monotone_polyline (src/core/polyline_nearest.hpp) against the full scan: the
// same point, bit for bit, on random x-monotone polylines (both directions), on adversarial
// ones (zig-zags steeper than the query's distance, equal-distance ties, grid-aligned points
// as the CTM's chains have) and for queries near, on, beyond the ends of, and far from them.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/polyline_nearest.hpp"

namespace catoptric {
namespace {

std::vector<Vec2> random_monotone(std::mt19937& rng, int n, bool up, bool grid, double wiggle) {
  std::uniform_real_distribution<double> step(grid ? 1 : 0.01, grid ? 4 : 1), y(-wiggle, wiggle);
  std::vector<Vec2> pts;
  double x = 0, yy = 0;
  for (int i = 0; i < n; ++i) {
    x += grid ? std::floor(step(rng)) : step(rng);
    yy = grid ? std::round(yy + y(rng)) : yy + y(rng);
    pts.push_back({up ? x : -x, yy});
  }
  return pts;
}

void expect_same(const std::vector<Vec2>& pts, Vec2 q, size_t& checked) {
  const Vec2 a = nearest_on_polyline(pts, q), b = nearest_on_monotone_polyline(pts, q);
  ASSERT_TRUE(a.x == b.x && a.y == b.y)
      << "query (" << q.x << ", " << q.y << "): full scan (" << a.x << ", " << a.y
      << "), monotone (" << b.x << ", " << b.y << "), " << pts.size() << " points";
  ++checked;
}

TEST(PolylineNearest, MonotoneScanAgreesWithTheFullScan) {
  std::mt19937 rng(7);
  size_t checked = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int n = 3 + int(rng() % 200);
    const bool up = trial % 2 == 0, grid = trial % 3 == 0;
    const double wiggle = trial % 5 == 0 ? 50.0 : 2.0;  // steep zig-zags in one case in five
    const std::vector<Vec2> pts = random_monotone(rng, n, up, grid, wiggle);
    double x0 = pts.front().x, x1 = pts.back().x;
    if (x0 > x1) std::swap(x0, x1);
    std::uniform_real_distribution<double> qx(x0 - 20, x1 + 20), qy(-100, 100), t(0, 1);
    for (int k = 0; k < 40; ++k) {
      Vec2 q{qx(rng), qy(rng)};
      if (k % 4 == 1) {  // on the polyline, or a vertex, or just beside one
        const size_t i = rng() % (pts.size() - 1);
        const double u = k % 8 == 1 ? 0.0 : t(rng);
        q = pts[i] + u * (pts[i + 1] - pts[i]);
        if (k % 16 == 5) q.y += 1e-9;
      }
      if (k % 4 == 2 && grid) q = {std::round(q.x), std::round(q.y)};  // ties on a grid
      expect_same(pts, q, checked);
    }
    expect_same(pts, {x0 - 1e6, 0}, checked);
    expect_same(pts, {0.5 * (x0 + x1), 1e9}, checked);
  }
  // Symmetric ties: a V whose two arms are equally far from a query on its axis.
  for (int n = 3; n < 40; ++n) {
    std::vector<Vec2> v;
    for (int i = 0; i < n; ++i) v.push_back({double(i), std::fabs(i - (n - 1) / 2.0)});
    for (double y : {-3.0, 0.0, 0.25, 5.0, 100.0}) expect_same(v, {(n - 1) / 2.0, y}, checked);
  }
  EXPECT_GT(checked, 120000u);
}

}  // namespace
}  // namespace catoptric
