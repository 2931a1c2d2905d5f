// The level-set tracer on functions whose zero sets are known in closed form: circles, a ring,
// shapes cut by the window, a window covered entirely, and a kink (a sqrt singularity).
#include <gtest/gtest.h>

#include <cmath>

#include "contour/level_set_tracer.hpp"
#include "exact_area.hpp"

namespace catoptric {
namespace {

const double kPi = std::acos(-1.0);

LevelSetFunction circle(Vec2 c, double r) {
  return [c, r](Vec2 p, Vec2& g) {
    const Vec2 d = p - c;
    const double l = length(d);
    g = l > 0 ? d / l : Vec2(1, 0);
    return l - r;
  };
}

using test::signed_area;

// Largest distance of a vertex from the circle, and of a chord's midpoint from it.
void circle_errors(const std::vector<Vec2>& l, Vec2 c, double r, double& vertex, double& chord) {
  vertex = chord = 0;
  for (size_t i = 0; i < l.size(); ++i) {
    const Vec2 p = l[i], q = l[(i + 1) % l.size()];
    vertex = std::max(vertex, std::fabs(length(p - c) - r));
    chord = std::max(chord, std::fabs(length(0.5 * (p + q) - c) - r));
  }
}

TEST(LevelSetTracer, CircleIsOneCounterClockwiseLoopWithinTolerance) {
  LevelSetOptions opt;
  opt.chord_tol = 1e-3;
  opt.point_tol = 1e-12;
  LevelSetTracer t(circle({0.1, -0.2}, 0.7), {{-2, -2}, {2, 2}}, opt);
  ASSERT_TRUE(t.trace_between({0.1, -0.2}, {1.5, -0.2}));
  ASSERT_EQ(t.loops().size(), 1u);
  const auto& l = t.loops()[0];
  EXPECT_NEAR(signed_area(l), kPi * 0.49, 0.01);
  double vertex, chord;
  circle_errors(l, {0.1, -0.2}, 0.7, vertex, chord);
  EXPECT_LT(vertex, 1e-11);
  EXPECT_LT(chord, 1e-3);
  EXPECT_LT(l.size(), 200u);  // steps follow the chord tolerance, not a fixed turn
  EXPECT_EQ(t.winding({0.1, -0.2}), 1);
  EXPECT_EQ(t.winding({1.0, 1.0}), 0);
  // A second start on the same loop is skipped.
  ASSERT_TRUE(t.trace_between({0.1, -0.2}, {0.1, 1.0}));
  EXPECT_EQ(t.loops().size(), 1u);
}

TEST(LevelSetTracer, RingHasAClockwiseHole) {
  LevelSetFunction ring = [](Vec2 p, Vec2& g) {
    const double l = length(p);
    g = l > 0 ? p / l : Vec2(1, 0);
    // Inside (negative) for 0.5 < |p| < 1.
    if (l > 0.75) return l - 1.0;
    g = -g;
    return 0.5 - l;
  };
  LevelSetOptions opt;
  opt.chord_tol = 1e-3;
  LevelSetTracer t(ring, {{-2, -2}, {2, 2}}, opt);
  ASSERT_TRUE(t.trace_between({0.75, 0}, {1.5, 0}));
  ASSERT_EQ(t.loops().size(), 1u);
  // The centre is a hole: reconcile finds the inner outline.
  ASSERT_TRUE(t.reconcile({0.0, 0.0}));
  ASSERT_EQ(t.loops().size(), 2u);
  EXPECT_LT(signed_area(t.loops()[1]), 0);
  EXPECT_EQ(t.winding({0, 0}), 0);
  EXPECT_EQ(t.winding({0.75, 0}), 1);
  EXPECT_EQ(t.winding({0, -0.8}), 1);
}

TEST(LevelSetTracer, CircleCutByTheWindowFollowsTheWindow) {
  LevelSetOptions opt;
  opt.chord_tol = 1e-3;
  // Circle of radius 1 at the origin; window [0, 2] x [-0.5, 0.5]: the region is the part of
  // the disc with x >= 0, |y| <= 0.5.
  LevelSetTracer t(circle({0, 0}, 1), {{0, -0.5}, {2, 0.5}}, opt);
  ASSERT_TRUE(t.trace_between({0.5, 0}, {1.5, 0}));
  ASSERT_EQ(t.loops().size(), 1u);
  const double expected = 2 * (0.5 * std::sqrt(0.75) / 2 + 0.5 * std::asin(0.5));  // integral
  EXPECT_NEAR(signed_area(t.loops()[0]), expected, 2e-3);
  EXPECT_EQ(t.winding({0.3, 0.2}), 1);
  EXPECT_EQ(t.winding({1.2, 0.0}), 0);
}

TEST(LevelSetTracer, RegionCoveringTheWindowIsTheWindow) {
  LevelSetTracer t(circle({0, 0}, 10), {{-1, -1}, {1, 1}}, {});
  ASSERT_TRUE(t.reconcile({0.2, 0.3}));
  ASSERT_EQ(t.loops().size(), 1u);
  EXPECT_NEAR(signed_area(t.loops()[0]), 4.0, 1e-12);
}

TEST(LevelSetTracer, DiscInsideTheWindowFoundFromAnInsidePoint) {
  LevelSetOptions opt;
  opt.chord_tol = 1e-4;
  LevelSetTracer t(circle({0.3, 0.3}, 0.01), {{-1, -1}, {1, 1}}, opt);
  ASSERT_TRUE(t.reconcile({0.3, 0.3})) << (t.problems().empty() ? "" : t.problems()[0]);
  ASSERT_EQ(t.loops().size(), 1u);
  // An inscribed polygon: short of the disc by at most chord_tol times the perimeter.
  EXPECT_NEAR(signed_area(t.loops()[0]), kPi * 1e-4, 1e-4 * 2 * kPi * 0.01);
}

TEST(LevelSetTracer, KinkOfASquareRootIsCrossed) {
  // f = y - g(x): the zero set is the graph of g(x) = sqrt(max(0, x)) - 0.5, whose slope is
  // unbounded at x = 0 (as a grazing chain's gap is). Region below the graph, cut by the window.
  LevelSetFunction f = [](Vec2 p, Vec2& g) {
    const double s = p.x > 0 ? std::sqrt(p.x) : 0;
    g = {p.x > 0 ? -0.5 / std::max(s, 1e-300) : 0, 1};
    return p.y - (s - 0.5);
  };
  LevelSetOptions opt;
  opt.chord_tol = 1e-3;
  LevelSetTracer t(f, {{-1, -1}, {1, 1}}, opt);
  ASSERT_TRUE(t.trace_between({0.5, -0.9}, {0.5, 0.9}));
  ASSERT_EQ(t.loops().size(), 1u);
  // Area below the graph within the window: from x=-1..0: 0.5 (y from -1 to -0.5), x=0..1:
  // integral of sqrt(x) + 0.5 = 2/3 + 0.5.
  EXPECT_NEAR(signed_area(t.loops()[0]), 0.5 + 2.0 / 3 + 0.5, 5e-3);
  for (const Vec2& v : t.loops()[0]) {
    const double on_window = std::min({v.x + 1, 1 - v.x, v.y + 1, 1 - v.y});
    // Distance to the curve, bounded above by the vertical and (where y > -0.5, x = (y + 0.5)^2)
    // the horizontal gap: next to the kink the curve is nearly vertical, and a vertex within
    // point_tol of it along the normal can be 1e-6 off vertically.
    double on_curve = std::fabs(v.y - ((v.x > 0 ? std::sqrt(v.x) : 0) - 0.5));
    if (v.y > -0.5) on_curve = std::min(on_curve, std::fabs(v.x - (v.y + 0.5) * (v.y + 0.5)));
    EXPECT_LT(std::min(on_window, on_curve), 1e-6) << v.x << " " << v.y;
  }
}

}  // namespace
}  // namespace catoptric
