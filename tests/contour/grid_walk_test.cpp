// The lattice walk (contour/grid_walk.hpp), the level-set tracer's fallback, on zero sets known
// in closed form: a circle, a lens (two corners), a ring (a hole, clockwise), a crescent with
// two cusps, and a strip thinner than the spacing; and the tracer on the lattice alone against
// dense sampling of a region with corners.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "contour/grid_walk.hpp"
#include "contour/level_set_tracer.hpp"
#include "exact_area.hpp"

namespace catoptric {
namespace {

const double kPi = std::acos(-1.0);

using test::signed_area;

double disc(Vec2 p, Vec2 c, double r) { return length(p - c) - r; }

GridWalkOptions lattice(double h) {
  GridWalkOptions o;
  o.spacing = h;
  o.origin = {-3.0001, -2.9997};  // off the shapes' symmetry lines
  o.point_tol = 1e-12;
  o.max_cells = 1 << 20;
  return o;
}

TEST(GridWalk, CircleIsACounterClockwiseLoopOnTheCircle) {
  const auto f = [](Vec2 p) { return disc(p, {0.1, -0.2}, 0.7); };
  std::vector<Vec2> loop;
  std::string why;
  ASSERT_TRUE(grid_walk(f, {0.8, -0.2}, lattice(0.01), loop, why)) << why;
  for (const Vec2& v : loop) EXPECT_LT(std::fabs(f(v)), 1e-11);
  // Vertices on the circle, chords at most a cell diagonal: the area within the sagitta's share.
  EXPECT_NEAR(signed_area(loop), kPi * 0.49, 2 * kPi * 0.7 * 0.0002 + 1e-6);
  EXPECT_GT(signed_area(loop), 0);
}

TEST(GridWalk, LensWithTwoCornersCloses) {
  // Two discs' intersection: f = max of both, with corners where the circles cross.
  const auto f = [](Vec2 p) { return std::max(disc(p, {-0.3, 0}, 0.5), disc(p, {0.3, 0}, 0.5)); };
  std::vector<Vec2> loop;
  std::string why;
  ASSERT_TRUE(grid_walk(f, {0.2, 0}, lattice(0.004), loop, why)) << why;
  for (const Vec2& v : loop) EXPECT_LT(std::fabs(f(v)), 1e-11);
  // Lens area 2 (r^2 acos(d / 2r) - (d / 2) sqrt(r^2 - d^2 / 4)), d = 0.6, r = 0.5.
  const double r = 0.5, d = 0.6;
  const double exact = 2 * (r * r * std::acos(d / (2 * r)) - 0.5 * d * std::sqrt(r * r - d * d / 4));
  // Each corner cut by at most a cell: within a few cells' area.
  EXPECT_NEAR(signed_area(loop), exact, 4 * 0.004 * 0.004 + 0.0002 * 2 * kPi * r);
  // The corners: vertices within one spacing of both (0, +-0.4).
  for (double y : {0.4, -0.4}) {
    double best = 1;
    for (const Vec2& v : loop) best = std::min(best, length(v - Vec2(0, y)));
    EXPECT_LT(best, 0.004 * std::sqrt(2.0));
  }
}

TEST(GridWalk, RingHoleIsClockwise) {
  const auto f = [](Vec2 p) { return std::max(disc(p, {0, 0}, 1.0), -disc(p, {0, 0}, 0.5)); };
  std::vector<Vec2> outer, inner;
  std::string why;
  ASSERT_TRUE(grid_walk(f, {1.0, 0}, lattice(0.01), outer, why)) << why;
  ASSERT_TRUE(grid_walk(f, {0.5, 0}, lattice(0.01), inner, why)) << why;
  EXPECT_NEAR(signed_area(outer), kPi, 0.01);
  EXPECT_NEAR(signed_area(inner), -kPi * 0.25, 0.01);
}

TEST(GridWalk, CrescentWithCuspsCloses) {
  // A disc minus a disc inside it and tangent to it at (1, 0): two horns meeting in a cusp.
  const auto f = [](Vec2 p) { return std::max(disc(p, {0, 0}, 1.0), -disc(p, {0.3, 0}, 0.7)); };
  std::vector<Vec2> loop;
  std::string why;
  ASSERT_TRUE(grid_walk(f, {-1.0, 0}, lattice(0.005), loop, why)) << why;
  for (const Vec2& v : loop) EXPECT_LT(std::fabs(f(v)), 1e-11);
  EXPECT_NEAR(signed_area(loop), kPi * (1 - 0.49), 0.01);
}

TEST(GridWalk, StripThinnerThanTheSpacingNeedsItsSample) {
  // A horizontal strip 0.001 thick and the lattice's spacing 0.01: its nodes miss the strip
  // unless one lies in it. From a sample in the strip the walk still closes a loop round it.
  const auto f = [](Vec2 p) { return std::max(std::fabs(p.y - 0.12345) - 0.0005, std::fabs(p.x) - 0.5); };
  std::vector<Vec2> loop;
  std::string why;
  EXPECT_FALSE(grid_walk(f, {0.1, 0.12395}, lattice(0.01), loop, why));
  EXPECT_NE(why.find("thinner than the spacing"), std::string::npos) << why;
  ASSERT_TRUE(grid_walk_from_anchor(f, {0.1, 0.12345}, {0.1, 0.12395}, lattice(0.01), loop, why)) << why;
  EXPECT_GT(signed_area(loop), 0);
  for (const Vec2& v : loop) EXPECT_LT(std::fabs(f(v)), 1e-11);
  // The loop runs along the strip: its vertices span it from end to end.
  double x0 = 1, x1 = -1;
  for (const Vec2& v : loop) x0 = std::min(x0, v.x), x1 = std::max(x1, v.x);
  EXPECT_LT(x0, -0.49);
  EXPECT_GT(x1, 0.49);
}

TEST(GridWalk, GivesUpPastItsCellBudget) {
  const auto f = [](Vec2 p) { return disc(p, {0, 0}, 1.0); };
  GridWalkOptions o = lattice(0.001);
  o.max_cells = 100;
  std::vector<Vec2> loop;
  std::string why;
  EXPECT_FALSE(grid_walk(f, {1.0, 0}, o, loop, why));
  EXPECT_NE(why.find("did not close"), std::string::npos) << why;
}

// The tracer on the lattice alone, on a region with corners and a hole (a rectangle with a lens
// cut out), against 200 000 random samples of its membership: a sample farther than two
// spacings from the loops is on the side they say.
TEST(GridWalk, TracerOnTheLatticeAloneAgreesWithSampling) {
  const LevelSetFunction f = [](Vec2 p, Vec2& g) {
    g = {0, 0};
    const double square = std::max(std::fabs(p.x) - 0.8, std::fabs(p.y) - 0.6);
    const double lens = std::max(disc(p, {-0.2, 0}, 0.4), disc(p, {0.2, 0}, 0.4));
    return std::max(square, -lens);
  };
  LevelSetOptions opt;
  opt.chord_tol = 0.005;
  opt.point_tol = 1e-12;
  opt.lattice_only = true;
  LevelSetTracer t(f, {{-1, -1}, {1, 1}}, opt);
  ASSERT_TRUE(t.trace_between({-0.7, 0.5}, {-0.9, 0.5})) << t.problems().front();
  ASSERT_TRUE(t.reconcile({0, 0}));  // inside the lens: the hole
  EXPECT_TRUE(t.problems().empty());
  EXPECT_EQ(t.loops().size(), 2u);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  int wrong = 0;
  for (int k = 0; k < 200000; ++k) {
    const Vec2 p{u(rng), u(rng)};
    Vec2 g;
    if (t.near_traced(p, 2 * opt.chord_tol)) continue;
    if ((f(p, g) < 0) != (t.winding(p) > 0)) ++wrong;
  }
  EXPECT_EQ(wrong, 0);
}

}  // namespace
}  // namespace catoptric
