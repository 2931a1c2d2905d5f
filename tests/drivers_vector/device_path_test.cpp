// common/device_path.hpp: a loop written with lines for its straight cubics and runs stays
// within the stated tolerance of the forest's loop, checked by dense sampling both ways
// (Hausdorff distance), on random loops with straight runs, nearly straight cubics on either
// side of the threshold, curves and degenerate pieces; and the straightness of a cubic does
// not depend on the direction it is walked (so shapes that share a chain write the same lines).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <unordered_map>
#include <vector>

#include "common/device_path.hpp"
#include "drivers_vector/vector_test_support.hpp"

namespace catoptric::test {
namespace {

using drivers::DeviceLoop;
using drivers::VectorPage;
using forest::Bezier;
using forest::lerp;
using forest::Point;

// Dense samples of a loop: 400 per cubic, whose chords are far within any tolerance tested.
std::vector<Point> samples_of(const std::vector<Bezier>& loop) {
  std::vector<Point> out;
  for (const Bezier& b : loop)
    for (int k = 0; k < 400; ++k) out.push_back(forest::bezier_point(b, k / 400.0));
  return out;
}

std::vector<Bezier> as_cubics(const DeviceLoop& loop) {
  std::vector<Bezier> out;
  Point at = loop.start;
  for (const drivers::DeviceSegment& s : loop.segments) {
    out.push_back(s.line ? Bezier{{at, lerp(at, s.end, 1.0 / 3), lerp(at, s.end, 2.0 / 3), s.end}}
                         : Bezier{{at, s.c1, s.c2, s.end}});
    at = s.end;
  }
  return out;
}

// Distances from points to a dense polyline, looked up in a grid of unit cells: every distance
// tested is far below one cell, so a point with no segment in its 3 x 3 cells is reported as
// one cell away (more than any tolerance tested).
class PolylineGrid {
 public:
  explicit PolylineGrid(const std::vector<Point>& poly) : poly_(poly) {
    for (size_t i = 0; i < poly.size(); ++i) {
      const Point a = poly[i], b = poly[(i + 1) % poly.size()];
      for (long x = cell(std::min(a.x, b.x)); x <= cell(std::max(a.x, b.x)); ++x)
        for (long y = cell(std::min(a.y, b.y)); y <= cell(std::max(a.y, b.y)); ++y)
          cells_[key(x, y)].push_back(i);
    }
  }
  double distance(Point p) const {
    double best = 1;
    for (long x = cell(p.x) - 1; x <= cell(p.x) + 1; ++x)
      for (long y = cell(p.y) - 1; y <= cell(p.y) + 1; ++y) {
        const auto it = cells_.find(key(x, y));
        if (it == cells_.end()) continue;
        for (size_t i : it->second)
          best = std::min(best, distance_to_segment(p, poly_[i], poly_[(i + 1) % poly_.size()]));
      }
    return best;
  }

 private:
  static long cell(double v) { return long(std::floor(v)); }
  static long long key(long x, long y) { return (long long)(x)*1000003 + y; }
  std::vector<Point> poly_;
  std::unordered_map<long long, std::vector<size_t>> cells_;
};

double hausdorff(const std::vector<Bezier>& a, const std::vector<Bezier>& b) {
  const std::vector<Point> sa = samples_of(a), sb = samples_of(b);
  const PolylineGrid ga(sa), gb(sb);
  double d = 0;
  for (const Point& p : sa) d = std::max(d, gb.distance(p));
  for (const Point& p : sb) d = std::max(d, ga.distance(p));
  return d;
}

// A random closed loop around the origin: each side is a run of 1 to 6 pieces, either
// straight (control points on the chord, in order, with sideways noise on both sides of the
// tolerance) with inner vertices a little off the line, or curved.
std::vector<Bezier> random_loop(std::mt19937& rng, double tol) {
  std::uniform_real_distribution<double> u(0, 1);
  const int sides = 3 + int(u(rng) * 5);
  std::vector<Point> corners;
  for (int i = 0; i < sides; ++i) {
    const double a = 2 * M_PI * (i + 0.3 * u(rng)) / sides, r = 20 + 30 * u(rng);
    corners.push_back({r * std::cos(a), r * std::sin(a)});
  }
  auto noise = [&](double scale) { return (2 * u(rng) - 1) * scale; };
  std::vector<Bezier> loop;
  for (int i = 0; i < sides; ++i) {
    const Point a = corners[i], d = corners[(i + 1) % sides];
    const double len = std::hypot(d.x - a.x, d.y - a.y);
    const Point n{-(d.y - a.y) / len, (d.x - a.x) / len};
    auto off = [&](Point p, double s) { return Point{p.x + n.x * s, p.y + n.y * s}; };
    const int pieces = 1 + int(u(rng) * 6);
    // 0 exact run; 1 run whose vertices and control points are off the line by up to twice
    // the tolerance; 2 single cubics bowed to one side by up to twice the tolerance; 3 curved.
    const int kind = int(u(rng) * 4);
    std::vector<Point> v{a};
    for (int k = 1; k < pieces; ++k)
      v.push_back(off(lerp(a, d, double(k) / pieces), kind == 1 ? noise(2 * tol) * u(rng) : 0.0));
    v.push_back(d);
    for (int k = 0; k < pieces; ++k) {
      const Point p = v[k], q = v[k + 1];
      double s1 = 0, s2 = 0, t1 = 1.0 / 3, t2 = 2.0 / 3;
      if (kind == 1) t1 = 0.5 * u(rng), t2 = 0.5 + 0.5 * u(rng), s1 = s2 = noise(2 * tol) * u(rng);
      if (kind == 2) s1 = s2 = noise(2 * tol);
      if (kind == 3) s1 = noise(len / pieces / 2), s2 = noise(len / pieces / 2);
      loop.push_back({{p, off(lerp(p, q, t1), s1), off(lerp(p, q, t2), s2), q}});
    }
  }
  if (u(rng) < 0.2) {  // a degenerate piece: a point, as the forest can hold
    const Point p = loop.back().p[3];
    loop.push_back({{p, p, p, p}});
  }
  return loop;
}

TEST(DevicePath, RandomLoopsStayWithinTheToleranceAndLoseTheirStraightPieces) {
  std::mt19937 rng(20261223);
  const VectorPage page;  // identity
  size_t cubics = 0, written_curves = 0, written_lines = 0;
  for (double tol : {0.01, 0.03, 0.25}) {
    for (int trial = 0; trial < 150; ++trial) {
      const std::vector<Bezier> loop = random_loop(rng, tol);
      const DeviceLoop d = drivers::device_loop(page, loop.data(), loop.size(), tol);
      ASSERT_FALSE(d.segments.empty());
      const Point end = d.segments.back().end;
      EXPECT_EQ(end.x, d.start.x);
      EXPECT_EQ(end.y, d.start.y);
      // The bound, plus the samples' own chord error (far below 1e-6 here).
      EXPECT_LE(hausdorff(loop, as_cubics(d)), tol + 1e-6) << "tol " << tol << " trial " << trial;
      cubics += loop.size();
      for (const auto& s : d.segments) (s.line ? written_lines : written_curves)++;
    }
  }
  // A quarter of the sides are exact runs of 1 to 6 pieces, each written as one line.
  EXPECT_LT(written_curves + written_lines, cubics * 9 / 10);
  EXPECT_GT(written_lines, 0u);
}

TEST(DevicePath, ExactRunsBecomeOneLineEachAndCurvesStayCubics) {
  // A square whose sides are each three exact straight cubics, and a quarter circle.
  std::vector<Bezier> loop;
  const Point c[4] = {{0, 0}, {30, 0}, {30, 30}, {0, 30}};
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 3; ++k) {
      const Point p = lerp(c[i], c[(i + 1) % 4], k / 3.0),
                  q = lerp(c[i], c[(i + 1) % 4], (k + 1) / 3.0);
      loop.push_back({{p, lerp(p, q, 1.0 / 3), lerp(p, q, 2.0 / 3), q}});
    }
  // Start the loop mid-side: the written loop must still have one line per side.
  std::rotate(loop.begin(), loop.begin() + 1, loop.end());
  const DeviceLoop d = drivers::device_loop(VectorPage{}, loop.data(), loop.size(), 0.01);
  ASSERT_EQ(d.segments.size(), 4u);
  for (const auto& s : d.segments) EXPECT_TRUE(s.line);

  const double k = 0.5523 * 10;
  const std::vector<Bezier> arc = {
      {{{10, 0}, {10, k}, {k, 10}, {0, 10}}},
      {{{0, 10}, {10.0 / 3, 20.0 / 3}, {20.0 / 3, 10.0 / 3}, {10, 0}}}};
  const DeviceLoop e = drivers::device_loop(VectorPage{}, arc.data(), arc.size(), 0.01);
  ASSERT_EQ(e.segments.size(), 2u);
  EXPECT_NE(e.segments[0].line, e.segments[1].line);  // the arc and its chord
}

TEST(DevicePath, StraightnessDoesNotDependOnTheDirection) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  int straight = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Point a{100 * u(rng), 100 * u(rng)}, d{100 * u(rng), 100 * u(rng)};
    const double s = 0.02 * std::pow(10.0, 2 * u(rng));
    const Point q[4] = {a,
                        {lerp(a, d, 0.3).x + s * u(rng), lerp(a, d, 0.3).y + s * u(rng)},
                        {lerp(a, d, 0.7).x + s * u(rng), lerp(a, d, 0.7).y + s * u(rng)},
                        d};
    const Point r[4] = {q[3], q[2], q[1], q[0]};
    ASSERT_EQ(drivers::is_straight(q, 0.01), drivers::is_straight(r, 0.01)) << trial;
    straight += drivers::is_straight(q, 0.01);
  }
  EXPECT_GT(straight, 1000);  // both outcomes are exercised
  EXPECT_LT(straight, 19000);
}

TEST(DevicePath, ToleranceIsAnEighthOfTheForestsOnTheDeviceAndNeverBelowTheFloor) {
  forest::Forest f;
  VectorPage page;
  page.scale = 4, page.scale_y = 4;
  f.tolerance = 0.1;
  EXPECT_DOUBLE_EQ(drivers::path_tolerance(f, page, 0.01), 0.05);
  f.tolerance = 0;
  EXPECT_DOUBLE_EQ(drivers::path_tolerance(f, page, 0.01), 0.01);
  f.tolerance = NAN;
  EXPECT_DOUBLE_EQ(drivers::path_tolerance(f, page, 0.01), 0.01);
}

}  // namespace
}  // namespace catoptric::test
