// weld_loops (methods/ctm/loop_weld.hpp) against brute force on random partitions of a square
// into cells, some cut again into quarters (their neighbours then have T-junctions), with the
// cut points rounded up to two grid steps off the edges they cut and some corners doubled a
// step apart, as Clipper's cuts leave them.
#include "methods/ctm/loop_weld.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <utility>

namespace catoptric {
namespace {

constexpr double kStep = 1.0 / (1 << 20);  // the grid
constexpr double kEps = 8 * kStep;

double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double t = std::clamp(dot(p - a, d) / dot(d, d), 0.0, 1.0);
  return length(p - (a + t * d));
}

double loop_distance(Vec2 p, const Polygon& l) {
  double best = HUGE_VAL;
  for (size_t i = 0; i < l.size(); ++i)
    best = std::min(best, segment_distance(p, l[i], l[(i + 1) % l.size()]));
  return best;
}

double area(const Polygon& l) {
  double a = 0;
  for (size_t i = 0; i < l.size(); ++i) {
    const Vec2 p = l[i], q = l[(i + 1) % l.size()];
    a += p.x * q.y - q.x * p.y;
  }
  return a / 2;
}

// A random partition: an n x n grid of unit cells, each counter-clockwise; a cell chosen to be
// cut is replaced by its four quarters. The quarters' new vertices on the cell's sides are
// moved off the side by up to two steps (rounded cuts); the neighbour keeps its straight side.
std::vector<Polygon> random_partition(std::mt19937& rng, int n) {
  std::uniform_int_distribution<int> coin(0, 2), off(-2, 2);
  std::vector<Polygon> cells;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = i, y = j;
      if (coin(rng) != 0) {
        cells.push_back({{x, y}, {x + 1, y}, {x + 1, y + 1}, {x, y + 1}});
        continue;
      }
      // The cut points, each a little off: shared by the quarters (one cut, as Clipper's
      // difference and intersection give the same rounded point) or a step apart.
      auto jitter = [&](Vec2 p, bool on_x_side) {
        if (on_x_side)
          p.y += off(rng) * kStep / 2;
        else
          p.x += off(rng) * kStep / 2;
        return p;
      };
      const Vec2 b = jitter({x + 0.5, y}, true), r = jitter({x + 1, y + 0.5}, false),
                 t = jitter({x + 0.5, y + 1}, true), l = jitter({x, y + 0.5}, false),
                 c{x + 0.5, y + 0.5};
      const Vec2 b2 = coin(rng) == 0 ? b + Vec2(kStep, 0) : b;  // the same cut a step apart
      cells.push_back({{x, y}, b, c, l});
      cells.push_back({b2, {x + 1, y}, r, c});
      cells.push_back({c, r, {x + 1, y + 1}, t});
      cells.push_back({l, c, t, {x, y + 1}});
    }
  return cells;
}

TEST(LoopWeld, LeavesNoTJunctionAndMovesNothingFartherThanEps) {
  std::mt19937 rng(20261224);
  size_t inserted = 0, welded = 0, configurations = 0;
  for (int round = 0; round < 300; ++round) {
    const int n = 2 + round % 5;
    const std::vector<Polygon> before = random_partition(rng, n);
    std::vector<Polygon> after = before;
    std::vector<Polygon*> ptrs;
    for (Polygon& l : after) ptrs.push_back(&l);
    const WeldStats st = weld_loops(ptrs, kEps, 0.25, round % 2 ? 2 : 1);
    inserted += st.inserted, welded += st.welded, ++configurations;
    for (size_t k = 0; k < after.size(); ++k) {
      // Nothing moved by more than eps, either way, and the area by at most perimeter x eps.
      for (const Vec2& p : after[k]) ASSERT_LE(loop_distance(p, before[k]), kEps * 1.0000001);
      for (const Vec2& p : before[k]) ASSERT_LE(loop_distance(p, after[k]), kEps * 1.0000001);
      EXPECT_NEAR(area(after[k]), area(before[k]), 4 * kEps * 4);
      // No vertex of another loop lies on this loop's edges but at their ends.
      for (size_t m = 0; m < after.size(); ++m) {
        if (m == k) continue;
        for (const Vec2& p : after[m])
          for (size_t e = 0; e < after[k].size(); ++e) {
            const Vec2 a = after[k][e], b = after[k][(e + 1) % after[k].size()];
            if (p == a || p == b) continue;
            ASSERT_GT(segment_distance(p, a, b), kEps)
                << "round " << round << ": a T-junction is left";
          }
      }
    }
    // So every inner edge is used twice, once each way, and every edge of the square's
    // border once.
    std::map<std::pair<std::pair<double, double>, std::pair<double, double>>, int> uses;
    for (const Polygon& l : after)
      for (size_t e = 0; e < l.size(); ++e) {
        const Vec2 a = l[e], b = l[(e + 1) % l.size()];
        ++uses[{{a.x, a.y}, {b.x, b.y}}];
      }
    for (const auto& [edge, count] : uses) {
      const auto& [a, b] = edge;
      // On the square's border: both ends within eps of one of its sides.
      auto near = [](double v, double w) { return std::abs(v - w) <= kEps; };
      const bool border =
          (near(a.first, 0) && near(b.first, 0)) || (near(a.first, n) && near(b.first, n)) ||
          (near(a.second, 0) && near(b.second, 0)) || (near(a.second, n) && near(b.second, n));
      ASSERT_EQ(count, 1) << "round " << round << ": an edge used twice the same way";
      if (!border) {
        ASSERT_EQ(uses.count({b, a}), 1u)
            << "round " << round << ": an edge used from one side only";
      }
    }
  }
  std::printf("  %zu partitions: %zu vertices inserted, %zu welded\n", configurations, inserted,
              welded);
  EXPECT_GT(inserted, 1000u);
  EXPECT_GT(welded, 100u);
}

// A sliver thinner than eps collapses under the weld; it is left as it was (and its
// neighbours are welded around it), never reduced to a loop of fewer than three vertices.
TEST(LoopWeld, ASliverThinnerThanEpsIsLeftWhole) {
  std::vector<Polygon> loops = {{{0, 0}, {1, 0}, {1, 2 * kStep}, {0, 2 * kStep}},
                                {{0, 2 * kStep}, {1, 2 * kStep}, {1, 1}, {0, 1}}};
  const std::vector<Polygon> before = loops;
  std::vector<Polygon*> ptrs{&loops[0], &loops[1]};
  weld_loops(ptrs, kEps, 0.25, 1);
  EXPECT_EQ(loops[0], before[0]);
  for (const Polygon& l : loops) EXPECT_GE(l.size(), 3u);
}

// Points each within eps of the next, along a line far longer than eps: the weld does not
// carry the far ones onto the first (nothing moves by more than eps in either coordinate).
TEST(LoopWeld, AChainOfNearPointsMovesNoPointFartherThanEps) {
  Polygon strip, below;
  for (int k = 0; k <= 20; ++k) strip.push_back({k * 6 * kStep, 0});  // 6 steps apart
  strip.push_back({20 * 6 * kStep, 1});
  strip.push_back({0, 1});
  below = {{0, 0}, {0, -1}, {20 * 6 * kStep, -1}, {20 * 6 * kStep, 0}};
  std::vector<Polygon> loops = {strip, below};
  std::vector<Polygon*> ptrs{&loops[0], &loops[1]};
  weld_loops(ptrs, kEps, 0.25, 1);
  for (size_t k = 0; k < loops.size(); ++k) {
    const Polygon& was = k == 0 ? strip : below;
    ASSERT_GE(loops[k].size(), 3u);
    for (const Vec2& p : was)
      EXPECT_LE(loop_distance(p, loops[k]), kEps * 1.0000001) << "the loop moved";
    for (const Vec2& p : loops[k])
      EXPECT_LE(loop_distance(p, was), kEps * 1.0000001) << "the loop moved";
  }
}

}  // namespace
}  // namespace catoptric
