// order_strokes (drivers/hpgl/stroke_order.hpp) against the brute-force scan it replaced: the
// same strokes in the same order, each reversed or not alike, on random strokes, hatch lines on a
// lattice (every distance a tie), closed and repeated strokes, outliers far off, several pens,
// a home far outside the strokes, and the strokes of a real plot.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "common/vector_page.hpp"
#include "fixtures/forest_fixtures.hpp"
#include "hpgl/plot_strokes.hpp"
#include "hpgl/stroke_order.hpp"

namespace catoptric::drivers {
namespace {

using forest::Point;

void expect_same_order(std::vector<Stroke> strokes, Point home, const std::string& name) {
  std::vector<Stroke> brute = strokes;
  order_strokes(strokes, home);
  order_strokes_brute_force(brute, home);
  ASSERT_EQ(strokes.size(), brute.size()) << name;
  for (size_t i = 0; i < strokes.size(); ++i) {
    ASSERT_EQ(strokes[i].pen, brute[i].pen) << name << ": stroke " << i;
    ASSERT_EQ(strokes[i].points.size(), brute[i].points.size()) << name << ": stroke " << i;
    for (size_t k = 0; k < strokes[i].points.size(); ++k) {
      ASSERT_EQ(strokes[i].points[k].x, brute[i].points[k].x) << name << ": stroke " << i;
      ASSERT_EQ(strokes[i].points[k].y, brute[i].points[k].y) << name << ": stroke " << i;
    }
  }
}

Stroke line(int pen, Point a, Point b) {
  return {pen, {a, b}, {}};
}

TEST(StrokeOrder, GridGivesTheBruteForceOrder) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<Stroke> s;
    const int kind = trial % 5;
    const int n = 50 + int(u(rng) * 3000);
    for (int k = 0; k < n; ++k) {
      const int pen = 1 + int(u(rng) * (kind == 4 ? 6 : 2));
      if (kind == 0) {  // random polylines
        Stroke st{pen, {}, {}};
        const int m = 2 + int(u(rng) * 3);
        for (int i = 0; i < m; ++i) st.points.push_back({1000 * u(rng), 700 * u(rng)});
        s.push_back(st);
      } else if (kind == 1) {  // hatch lines on a lattice: ties everywhere
        const double y = std::floor(u(rng) * 60) * 4, x0 = std::floor(u(rng) * 50) * 4;
        s.push_back(line(pen, {x0, y}, {x0 + 4 * (1 + std::floor(u(rng) * 5)), y}));
      } else if (kind == 2) {  // closed strokes and exact repeats
        const Point c{std::floor(u(rng) * 20) * 10, std::floor(u(rng) * 20) * 10};
        s.push_back({pen, {c, {c.x + 5, c.y}, {c.x, c.y + 5}, c}, {}});
        if (u(rng) < 0.3) s.push_back(s.back());
      } else if (kind == 3) {  // a dense cluster and a few far outliers
        const double far = u(rng) < 0.02 ? 1e6 : 1;
        const Point a{far * 10 * u(rng), far * 10 * u(rng)};
        s.push_back(line(pen, a, {a.x + u(rng), a.y + u(rng)}));
      } else {  // many pens, points at the same few places
        const Point a{std::floor(u(rng) * 3), std::floor(u(rng) * 3)};
        s.push_back(line(pen, a, {std::floor(u(rng) * 3), std::floor(u(rng) * 3)}));
      }
    }
    const Point home = trial % 3 == 0 ? Point{-5e4, 3e4} : Point{0, 0};
    expect_same_order(s, home,
                      "trial " + std::to_string(trial) + " (kind " + std::to_string(kind) + ")");
  }
}

TEST(StrokeOrder, RealPlotInTheBruteForceOrder) {
  for (const auto& [name, f] : {std::pair{"discs", fixtures::fixture_discs()},
                                std::pair{"many", fixtures::fixture_many(200)}}) {
    const VectorPage page = vector_page(f, DriverOptions{}, {1016, false, "297x210mm", 96});
    const std::vector<Stroke> s = boundary_strokes(f, page, {});
    ASSERT_GE(s.size(), 4u) << name;
    expect_same_order(s, {0, 0}, name);
  }
}

}  // namespace
}  // namespace catoptric::drivers
