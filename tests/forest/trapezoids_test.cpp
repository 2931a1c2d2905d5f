// The trapezoid decomposition's shortcuts give its plain definition's results bit for bit (the
// file format depends on it: writer and reader derive the same trapezoids): segment_t_at_x is
// 60 halvings of [0, 1], and a slab's sides are ordered by their exact heights at its middle.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "forest/forest.hpp"
#include "forest/trapezoids.hpp"
#include "methods/ctm/shared_chains.hpp"
#include "region/region.hpp"

namespace catoptric {
namespace {

double plain_x_at(const forest::Bezier& c, double t) {
  const double s = 1 - t;
  return s * s * s * c.p[0].x + 3 * s * s * t * c.p[1].x + 3 * s * t * t * c.p[2].x + t * t * t * c.p[3].x;
}

double plain_t_at_x(const forest::Bezier& c, double x) {
  double lo = 0, hi = 1;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (plain_x_at(c, mid) < x ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(SegmentTAtX, IsSixtyHalvingsBitForBit) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1), v(0, 1);
  for (int i = 0; i < 20000; ++i) {
    const double x0 = u(rng), w = i % 17 == 0 ? 0.0 : v(rng) * std::pow(10.0, -int(i % 9));
    double a = v(rng), c = v(rng);
    if (a > c) std::swap(a, c);
    if (i % 3 == 0) a = 1.0 / 3, c = 2.0 / 3;  // straight
    if (i % 5 == 0) a = c = 0;                  // clamped inner points
    forest::Bezier b{{{x0, u(rng)}, {x0 + a * w, u(rng)}, {x0 + c * w, u(rng)}, {x0 + w, u(rng)}}};
    double x = x0 + w * v(rng);
    if (i % 7 == 0) x = x0;
    if (i % 11 == 0) x = x0 + w;
    if (i % 13 == 0) x = x0 - 1;
    if (i % 19 == 0) x = NAN;
    const double want = plain_t_at_x(b, x);
    ASSERT_TRUE(same_bits(forest::segment_t_at_x(b, x), want)) << i;
    // A few halvings at a time: the same, and always bracketing the result.
    forest::TAtXSearch s;
    while (!s.done()) {
      forest::narrow_t_at_x(b, x, s, 1 + i % 13);
      ASSERT_LE(s.lo, want);
      ASSERT_GE(s.hi, want);
    }
    ASSERT_TRUE(same_bits(s.t(), want)) << i;
  }
}

// decompose_trapezoids as first written: every side's exact height at each slab's middle.
std::vector<forest::Trapezoid> plain_decomposition(const std::vector<std::vector<forest::Bezier>>& chains,
                                                   const std::vector<forest::Loop>& loops) {
  struct Side {
    forest::ChainRef ref;
    std::vector<forest::Bezier> curve;
    double x0, x1;
  };
  auto y_at = [](const std::vector<forest::Bezier>& chain, double x) {
    for (const forest::Bezier& b : chain) {
      if (b.p[3].x < x) continue;
      const double t = plain_t_at_x(b, x), s = 1 - t;
      return s * s * s * b.p[0].y + 3 * s * s * t * b.p[1].y + 3 * s * t * t * b.p[2].y + t * t * t * b.p[3].y;
    }
    return chain.back().p[3].y;
  };
  std::vector<Side> sides;
  std::vector<double> xs;
  for (const forest::Loop& l : loops)
    for (const forest::ChainRef& r : l.chains) {
      const std::vector<forest::Bezier>& c = chains[r.chain];
      const double a = c.front().p[0].x, b = c.back().p[3].x;
      if (a == b) continue;
      const forest::ChainRef lr{r.chain, b < a};
      sides.push_back({lr, forest::oriented_chain(chains, lr), std::min(a, b), std::max(a, b)});
      xs.push_back(std::min(a, b)), xs.push_back(std::max(a, b));
    }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::vector<forest::Trapezoid> out;
  std::vector<std::pair<size_t, size_t>> open_pairs;
  std::vector<size_t> open_index;
  for (size_t i = 0; i + 1 < xs.size(); ++i) {
    const double a = xs[i], b = xs[i + 1], mid = 0.5 * (a + b);
    std::vector<std::pair<double, size_t>> spanning;
    for (size_t s = 0; s < sides.size(); ++s)
      if (sides[s].x0 <= a && sides[s].x1 >= b) spanning.push_back({y_at(sides[s].curve, mid), s});
    std::sort(spanning.begin(), spanning.end());
    std::vector<std::pair<size_t, size_t>> pairs;
    for (size_t k = 0; k + 1 < spanning.size(); k += 2) pairs.push_back({spanning[k].second, spanning[k + 1].second});
    std::vector<size_t> index(pairs.size());
    for (size_t k = 0; k < pairs.size(); ++k) {
      auto it = std::find(open_pairs.begin(), open_pairs.end(), pairs[k]);
      if (it != open_pairs.end() && out[open_index[size_t(it - open_pairs.begin())]].x1 == a) {
        index[k] = open_index[size_t(it - open_pairs.begin())];
        out[index[k]].x1 = b;
      } else {
        forest::Trapezoid t;
        t.x0 = a, t.x1 = b;
        t.bottom_chains = {sides[pairs[k].first].ref};
        t.top_chains = {sides[pairs[k].second].ref};
        index[k] = out.size();
        out.push_back(std::move(t));
      }
    }
    open_pairs = pairs;
    open_index = index;
  }
  for (forest::Trapezoid& t : out) {
    t.bottom = forest::restrict_to_slab(chains, t.bottom_chains, t.x0, t.x1);
    t.top = forest::restrict_to_slab(chains, t.top_chains, t.x0, t.x1);
  }
  return out;
}

void expect_same_sides(const std::vector<forest::Bezier>& a, const std::vector<forest::Bezier>& b, int trial) {
  ASSERT_EQ(a.size(), b.size()) << trial;
  for (size_t k = 0; k < a.size(); ++k)
    for (int j = 0; j < 4; ++j) {
      ASSERT_TRUE(same_bits(a[k].p[j].x, b[k].p[j].x)) << trial;
      ASSERT_TRUE(same_bits(a[k].p[j].y, b[k].p[j].y)) << trial;
    }
}

// A random polygon around c: star-shaped, or a thin crescent (an arc and, back along it, the
// same arc a few grid steps inside), whose slabs' sides are nearly level at their middles.
Polygon random_loop(std::mt19937_64& rng, Vec2 c, double r, int n, bool crescent) {
  std::uniform_real_distribution<double> u(0.3, 1.0);
  const double pi = std::acos(-1.0);
  Polygon p;
  if (crescent) {
    for (int i = 0; i < n; ++i) p.push_back(c + r * Vec2(std::cos(pi * i / (n - 1)), std::sin(pi * i / (n - 1))));
    for (int i = n - 2; i >= 1; --i) {
      const double inset = 4e-12 * (1 + i % 3);
      p.push_back(c + (r - inset) * Vec2(std::cos(pi * i / (n - 1)), std::sin(pi * i / (n - 1))));
    }
    return p;
  }
  for (int i = 0; i < n; ++i) {
    const double a = 2 * pi * i / n;
    p.push_back(c + r * u(rng) * Vec2(std::cos(a), std::sin(a)));
  }
  return p;
}

TEST(TrapezoidDecompose, IsTheDecompositionByExactHeights) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const Grid g(1.0);
  for (int trial = 0; trial < 80; ++trial) {
    Region r = Region::from_loops(g, {random_loop(rng, {0, 0}, 0.9, 7 + trial, trial % 2 == 1)});
    r = r.unite(Region::from_loops(g, {random_loop(rng, {u(rng) * 0.5, u(rng) * 0.5}, 0.5, 9 + trial % 5, false)}));
    r = r.subtract(Region::from_loops(g, {random_loop(rng, {u(rng) * 0.2, u(rng) * 0.2}, 0.2, 6, false)}));
    SharedChains shared(g, trial % 3 == 0 ? 1e-9 : 1e-3);  // straight chains, or fitted cubics
    const std::vector<Polygon> loops = r.loops();
    const std::vector<std::vector<int>> vertices = shared.add_loops(loops);
    shared.build(1);
    std::vector<forest::Loop> boundary;
    for (const std::vector<int>& v : vertices) {
      forest::Loop fl;
      fl.chains = shared.loop_refs(v);
      boundary.push_back(std::move(fl));
    }
    const std::vector<forest::Trapezoid> got = forest::decompose_trapezoids(shared.chains(), boundary);
    const std::vector<forest::Trapezoid> want = plain_decomposition(shared.chains(), boundary);
    ASSERT_EQ(got.size(), want.size()) << trial;
    for (size_t k = 0; k < got.size(); ++k) {
      ASSERT_TRUE(same_bits(got[k].x0, want[k].x0) && same_bits(got[k].x1, want[k].x1)) << trial;
      ASSERT_EQ(got[k].bottom_chains.size(), want[k].bottom_chains.size()) << trial;
      ASSERT_EQ(got[k].bottom_chains[0].chain, want[k].bottom_chains[0].chain) << trial;
      ASSERT_EQ(got[k].top_chains[0].chain, want[k].top_chains[0].chain) << trial;
      expect_same_sides(got[k].bottom, want[k].bottom, trial);
      expect_same_sides(got[k].top, want[k].top, trial);
    }
  }
}

}  // namespace
}  // namespace catoptric
