// The fixtures' own promises, checked independently of any driver: the Bezier loops enclose the
// closed-form areas (Green's theorem, integrated exactly by 3-point Gauss-Legendre: x y' is a
// degree-5 polynomial on a cubic), the trapezoids tile the same region, and loops are closed.
#include <gtest/gtest.h>

#include <cmath>

#include "fixtures/forest_fixtures.hpp"

namespace catoptric::fixtures {
namespace {

// Signed area under the nonzero rule of closed loops: sum of 1/2 ∮ (x dy - y dx).
double bezier_area(const forest::Bezier& b) {
  const double g[3] = {0.5 - std::sqrt(0.15), 0.5, 0.5 + std::sqrt(0.15)},
               w[3] = {5 / 18.0, 8 / 18.0, 5 / 18.0};
  double a = 0;
  for (int k = 0; k < 3; ++k) {
    const double t = g[k], s = 1 - t;
    const double c[4] = {s * s * s, 3 * s * s * t, 3 * s * t * t, t * t * t};
    const double d[4] = {-3 * s * s, 3 * s * s - 6 * s * t, 6 * s * t - 3 * t * t, 3 * t * t};
    double x = 0, y = 0, dx = 0, dy = 0;
    for (int i = 0; i < 4; ++i)
      x += c[i] * b.p[i].x, y += c[i] * b.p[i].y, dx += d[i] * b.p[i].x, dy += d[i] * b.p[i].y;
    a += w[k] * 0.5 * (x * dy - y * dx);
  }
  return a;
}

double loops_area(const std::vector<forest::Loop>& loops) {
  double a = 0;
  for (const auto& l : loops)
    for (const auto& b : l.segments) a += bezier_area(b);
  return a;
}

double trapezoids_area(const std::vector<forest::Trapezoid>& ts) {
  double a = 0;
  for (const auto& t : ts) {
    // The loop bottom (left to right), right side, top reversed, left side.
    for (const auto& b : t.top) a -= bezier_area(b);
    for (const auto& b : t.bottom) a += bezier_area(b);
    const auto& bl = t.bottom.front().p[0];
    const auto& br = t.bottom.back().p[3];
    const auto& tl = t.top.front().p[0];
    const auto& tr = t.top.back().p[3];
    a += 0.5 * (br.x * tr.y - tr.x * br.y) + 0.5 * (tl.x * bl.y - bl.x * tl.y);
  }
  return a;
}

void expect_closed(const std::vector<forest::Loop>& loops) {
  for (const auto& l : loops) {
    ASSERT_FALSE(l.segments.empty());
    for (size_t k = 0; k < l.segments.size(); ++k) {
      const auto& a = l.segments[k].p[3];
      const auto& b = l.segments[(k + 1) % l.segments.size()].p[0];
      EXPECT_EQ(a.x, b.x);
      EXPECT_EQ(a.y, b.y);
    }
  }
}

TEST(ForestFixtures, DiscRegionsHaveClosedFormAreas) {
  const forest::Forest f = fixture_discs();
  const auto areas = fixture_discs_areas();
  ASSERT_EQ(f.subdivision.size(), areas.size());
  for (size_t i = 0; i < areas.size(); ++i) {
    SCOPED_TRACE(i);
    expect_closed(f.subdivision[i].boundary);
    // Cubic arcs of <= 22.5 degrees: relative area error < 1.4e-7.
    EXPECT_NEAR(loops_area(f.subdivision[i].boundary), areas[i], 2e-7);
    EXPECT_NEAR(trapezoids_area(f.subdivision[i].trapezoids), areas[i], 2e-7);
  }
  EXPECT_EQ(f.subdivision[3].boundary.size(), 2u);  // the annulus: outer loop and hole
}

TEST(ForestFixtures, AdditiveDiscsAndPhongSquare) {
  const forest::Forest f = fixture_discs();
  const auto cs = fixture_discs_circles();
  for (size_t i = 0; i < cs.size(); ++i)
    EXPECT_NEAR(loops_area(f.additive[i].boundary), M_PI * cs[i].r * cs[i].r, 2e-7);
  const forest::Forest p = fixture_phong();
  EXPECT_NEAR(loops_area(p.subdivision[0].boundary), 1.0, 1e-12);
  EXPECT_EQ(p.subdivision[0].colour.mesh.size(), 4u);
}

TEST(ForestFixtures, ManyDiscsFormATree) {
  const forest::Forest f = fixture_many(100);
  ASSERT_EQ(f.subdivision.size(), 100u);
  for (size_t k = 0; k < f.nodes.size(); ++k) {
    const auto& n = f.nodes[k];
    EXPECT_EQ(n.string.size(), n.level + 1);
    if (n.parent >= 0) {
      EXPECT_LT(uint32_t(n.parent), k);
    }
  }
  for (const auto& p : f.subdivision) {
    EXPECT_GE(p.x_min, -1.0);
    EXPECT_LE(p.x_max, 1.0);
    EXPECT_GE(p.y_min, -0.75);
    EXPECT_LE(p.y_max, 0.75);
  }
}

}  // namespace
}  // namespace catoptric::fixtures
