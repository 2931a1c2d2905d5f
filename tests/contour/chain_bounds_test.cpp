// The interval enclosures of ray bundles (contour/chain_bounds.hpp) against brute force: on
// random scenes, strings and boxes, every densely sampled image point where the chain exists
// has its gap inside the enclosure, and a box said to miss has no point where the chain
// exists. Tightness is measured too (how much wider the enclosure is than the sampled range).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <algorithm>
#include <random>

#include "contour/chain_bounds.hpp"
#include "contour/extended_chain.hpp"
#include "core/interval.hpp"
#include "scene/random_scene.hpp"

namespace catoptric {
namespace {

TEST(Interval, OperationsEncloseSampledResults) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int trial = 0; trial < 2000; ++trial) {
    double a0 = u(rng), a1 = u(rng), b0 = u(rng), b1 = u(rng);
    if (a0 > a1) std::swap(a0, a1);
    if (b0 > b1) std::swap(b0, b1);
    const Interval A(a0, a1), B(b0, b1);
    for (int s = 0; s < 20; ++s) {
      // Samples of the operands, kept inside them (a0 + (a1 - a0) can round past a1).
      const double x = std::min(a1, a0 + (a1 - a0) * s / 19), y = std::min(b1, b0 + (b1 - b0) * ((s * 7) % 20) / 19);
      EXPECT_TRUE((A + B).contains(x + y));
      EXPECT_TRUE((A - B).contains(x - y));
      EXPECT_TRUE((A * B).contains(x * y));
      EXPECT_TRUE(square(A).contains(x * x));
      if (!B.contains(0)) {
        EXPECT_TRUE((A / B).contains(x / y));
      }
      if (x >= 0) {
        EXPECT_TRUE(sqrt_nonneg(A).contains(std::sqrt(x)));
      }
    }
  }
  // Rounding is outward: 0.1 + 0.2 is not exactly representable.
  const Interval s = Interval(0.1) + Interval(0.2);
  EXPECT_LT(s.lo, 0.1 + 0.2);
  EXPECT_GT(s.hi, 0.1 + 0.2);
}

struct Tightness {
  double sum_ratio = 0;
  int n = 0;
};

// Random strings of the scene up to `levels`, random boxes of the image; dense samples inside.
void check_scene(const Scene& scene, int levels, std::mt19937& rng, Tightness& tight, int& checked) {
  const Camera cam(scene);
  const int n = int(scene.spheres.size());
  std::uniform_int_distribution<int> pick(0, n - 1);
  std::uniform_real_distribution<double> ux(-cam.half_width(), cam.half_width()), uy(-cam.half_height(), cam.half_height());
  std::uniform_real_distribution<double> usize(-4, -0.5);
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<int> chain;
    const int len = std::uniform_int_distribution<int>(0, levels)(rng);
    for (int k = 0; k < len; ++k) {
      int s;
      do s = pick(rng);
      while (!chain.empty() && s == chain.back());
      chain.push_back(s);
    }
    std::reverse(chain.begin(), chain.end());  // S0 first
    int x;
    do x = pick(rng);
    while (!chain.empty() && x == chain.front());
    const ChainBounds bounds(scene, cam, chain);
    const ExtendedChain exact(scene, cam, chain);
    const double size = std::pow(10.0, usize(rng)) * cam.half_height();
    const double x0 = ux(rng), y0 = uy(rng);
    const CellBundle cell = bounds.cell(x0, y0, x0 + size, y0 + size);
    const Bundle<Affine>& rb = cell.affine;
    const RayBundle natural = bounds.bundle(x0, y0, x0 + size, y0 + size);
    const Interval gn = bounds.gap(natural, x);
    const ChainBounds::GapBounds gb = bounds.gap(cell, x);
    const Interval g = gb.value;
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    bool any = false, all = true;
    constexpr int kN = 24;
    for (int i = 0; i <= kN; ++i)
      for (int j = 0; j <= kN; ++j) {
        const Vec2 p{x0 + size * i / kN, y0 + size * j / kN};
        bool exists;
        const Ray ray = exact.ray(p, &exists);
        all = all && exists;
        if (!exists) continue;
        any = true;
        const double v = exact.gap(ray, x);
        lo = std::min(lo, v), hi = std::max(hi, v);
        ASSERT_TRUE(rb.exists && natural.exists) << "a point where the chain exists in a box said to miss";
        EXPECT_GE(v, g.lo) << "gap below its lower bound";
        EXPECT_GE(v, gn.lo) << "gap below its natural lower bound";
        if (natural.everywhere) {
          EXPECT_LE(v, gn.hi) << "gap above its natural upper bound";
        }
        if (rb.everywhere) {
          EXPECT_LE(v, g.hi) << "gap above its upper bound";
        }
        if (std::isfinite(gb.strip)) {
          // The affine form: within r of its linear part at every point of the cell.
          const double ex = (p.x - (x0 + 0.5 * size)) / (0.5 * size), ey = (p.y - (y0 + 0.5 * size)) / (0.5 * size);
          const double linear = gb.form.c + gb.form.a * ex + gb.form.b * ey;
          EXPECT_LE(std::fabs(v - linear), gb.form.r * (1 + 1e-9) + 1e-15) << "gap off its affine form";
        }
        ++checked;
      }
    if (rb.everywhere || natural.everywhere) {
      EXPECT_TRUE(all) << "a box said to be inside has a point where the chain misses; chain length " << chain.size() << " box " << x0 << " " << y0 << " " << size << (cam.projection() == Projection::kOrthographic ? " ortho" : "");
    }
    if (any && rb.everywhere && hi > lo) {
      tight.sum_ratio += (g.hi - g.lo) / (hi - lo);
      ++tight.n;
    }
  }
}

TEST(ChainBounds, EncloseTheExactChainOnRandomScenesAndBoxes) {
  std::mt19937 rng(11);
  Tightness tight;
  int checked = 0;
  for (int s = 0; s < 30; ++s) {
    RandomSceneOptions o;
    o.spheres = 3 + s % 6;
    o.orthographic = s % 5 == 4;
    const Scene scene = random_scene(100 + s, o);
    check_scene(scene, 1 + s % 4, rng, tight, checked);
  }
  EXPECT_GT(checked, 10000);
  ASSERT_GT(tight.n, 50);
  std::printf("mean enclosure width / sampled range: %.2f over %d boxes\n", tight.sum_ratio / tight.n, tight.n);
}

}  // namespace
}  // namespace catoptric
