// LoopStrips (src/core/loop_strips.hpp) against a pass over every edge: winding numbers, and
// "some edge within d", on random star loops, spirals and loops with horizontal edges and
// vertices on strip boundaries, for points inside, outside, on vertices and beyond the strips.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/loop_strips.hpp"

namespace catoptric {
namespace {

double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double l2 = dot(ab, ab);
  const double u = l2 > 0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
  return length(a + u * ab - p);
}

TEST(LoopStrips, AgreeWithAPassOverEveryEdge) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1), r(0.2, 1.0);
  size_t checked = 0, inside = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<std::vector<Vec2>> loops;
    const int count = 1 + trial % 3;
    for (int l = 0; l < count; ++l) {
      std::vector<Vec2> loop;
      const int n = 3 + int(rng() % 120);
      const Vec2 c{0.5 * u(rng), 0.5 * u(rng)};
      for (int i = 0; i < n; ++i) {
        const double a = 2 * std::acos(-1.0) * i / n;
        Vec2 v = c + r(rng) * Vec2(std::cos(a), std::sin(a));
        if (trial % 4 == 1)
          v = {std::round(v.x * 8) / 8, std::round(v.y * 8) / 8};  // flat edges, repeats
        loop.push_back(v);
      }
      if (trial % 5 == 2) std::reverse(loop.begin(), loop.end());  // clockwise: negative windings
      loops.push_back(loop);
    }
    const double strip = trial % 7 == 0 ? 10.0 : 0.01 + 0.2 * std::fabs(u(rng));
    const LoopStrips strips(loops, strip, trial % 11 == 0 ? 3 : 1u << 16);
    for (int k = 0; k < 300; ++k) {
      Vec2 p{1.6 * u(rng), 1.6 * u(rng)};
      if (k % 5 == 0) p = loops[rng() % loops.size()][0];     // on a vertex
      if (k % 7 == 0) p.y = std::round(p.y / strip) * strip;  // on a strip boundary
      if (k % 13 == 0) p.y = 3 * (k % 2 ? 1 : -1);            // beyond every strip
      int w = 0;
      for (const auto& loop : loops)
        for (size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++)
          w += winding_crossing(loop[j], loop[i], p);
      ASSERT_EQ(strips.winding(p), w) << "trial " << trial << " point " << p.x << ", " << p.y;
      inside += w != 0;
      const double d = 0.002 + 0.1 * std::fabs(u(rng));
      bool near = false;
      for (const auto& loop : loops)
        for (size_t i = 0; i < loop.size() && !near; ++i)
          near = segment_distance(p, loop[i], loop[(i + 1) % loop.size()]) <= d;
      ASSERT_EQ(strips.any_edge(
                    p.y - d, p.y + d,
                    [&](const LoopStrips::Edge& e) { return segment_distance(p, e.a, e.b) <= d; }),
                near)
          << "trial " << trial;
      ++checked;
    }
  }
  EXPECT_GT(inside, checked / 10);  // the loops hold many of the points
  EXPECT_TRUE(LoopStrips().empty());
  EXPECT_EQ(LoopStrips().winding({0, 0}), 0);
}

}  // namespace
}  // namespace catoptric
