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
#include "core/affine.hpp"
#include "core/interval.hpp"
#include "region/zoom_family.hpp"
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

// Every operation's form encloses the operation's exact result at every point of the box and
// for every value of the operands' remainders, rounding included: the results are checked in
// long double (64-bit mantissa, so their own rounding is 2^-11 of the forms' margins) on forms
// with large and tiny linear parts, exact constants (where only rounding makes the remainder)
// and magnitudes from 1e-75 to 1e75.
TEST(Affine, OperationsEncloseSampledResults) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1), mag(-300, 300), rel(-16, 0);
  using L = long double;
  auto value = [](const Affine& f, L ex, L ey, L e) { return L(f.c) + L(f.a) * ex + L(f.b) * ey + L(f.r) * e; };
  // |exact - linear part| <= r: the form's remainder covers what its linear part misses.
  auto encloses = [](const Affine& f, L exact, L ex, L ey) {
    const L lin = L(f.c) + L(f.a) * ex + L(f.b) * ey;
    return std::fabs(exact - lin) <= L(f.r) * (1 + 0x1p-60L);
  };
  auto random_form = [&](bool constant) {
    const double scale = std::pow(10.0, mag(rng) / 4), spread = constant ? 0 : std::pow(10.0, rel(rng)) * scale;
    return Affine(u(rng) * scale, u(rng) * spread, u(rng) * spread, constant ? 0.0 : std::fabs(u(rng)) * spread * 1e-3);
  };
  int checked = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const Affine x = random_form(trial % 3 == 0), y = random_form(trial % 5 == 0);
    const Affine sum = x + y, diff = x - y, prod = x * y, sq = square(x);
    for (int s = 0; s < 16; ++s) {
      const L ex = u(rng), ey = u(rng), e1 = u(rng), e2 = u(rng);
      const L X = value(x, ex, ey, e1), Y = value(y, ex, ey, e2);
      EXPECT_TRUE(encloses(sum, X + Y, ex, ey)) << trial;
      EXPECT_TRUE(encloses(diff, X - Y, ex, ey)) << trial;
      EXPECT_TRUE(encloses(prod, X * Y, ex, ey)) << trial;
      EXPECT_TRUE(encloses(sq, X * X, ex, ey)) << trial;
      const Interval rx = x.range(), ry = y.range();
      if (rx.lo > 0) {
        EXPECT_TRUE(encloses(sqrt_nonneg(x), std::sqrt(X), ex, ey)) << trial;
      }
      if (ry.lo > 0 || ry.hi < 0) {
        EXPECT_TRUE(encloses(reciprocal(y), 1 / Y, ex, ey)) << trial;
      }
      ++checked;
    }
  }
  EXPECT_EQ(checked, 4000 * 16);
  // A product of exact constants has a remainder of its rounding only: 0.1 * 0.3 is inexact.
  const Affine p = Affine(0.1) * Affine(0.3);
  EXPECT_GT(p.r, 0);
  EXPECT_LT(p.r, 1e-15);
  EXPECT_TRUE(encloses(p, L(0.1) * L(0.3), 0, 0));
}

struct Tightness {
  double sum_ratio = 0;
  int n = 0;
  int cone_culls = 0, affine_culls = 0, boxes = 0;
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
    const BundleCone cone = bounds.cone(cell);
    const bool cone_culls = !bounds.may_reach(cone, x);
    tight.cone_culls += cone_culls, tight.affine_culls += g.lo > 0, ++tight.boxes;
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
        // The cone holds the ray (the brute-force check of the cone test): its origin within
        // apex_radius, its direction within the spread; and a sample that sees X is not culled.
        if (cone.bounded) {
          EXPECT_LE(length(ray.origin - cone.apex), cone.apex_radius * (1 + 1e-12) + 1e-300) << "origin outside the cone's ball";
          EXPECT_GE(dot(normalize(ray.dir), cone.axis), cone.cos_spread - 1e-12) << "direction outside the cone";
        }
        if (v < 0) {
          EXPECT_FALSE(cone_culls) << "the cone test culled a sphere that a sample sees";
        }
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
  // The cone test is looser than the affine gap but must cull something, or it costs for nothing.
  std::printf("culled: cone %d, affine %d of %d boxes\n", tight.cone_culls, tight.affine_culls, tight.boxes);
  EXPECT_GT(tight.cone_culls, tight.boxes / 10);
}

// The cone test where it matters: boxes around a point at which the chain's ray meets X (found
// by sampling), from 10^-4 to 10^-0.5 of the image height, at random offsets. No such box may
// be culled. 1 000 configurations: random scenes (tight clusters among them), strings up to
// level 4, perspective and orthographic; a third are the stability tests' tight clusters
// (gaps of 1% to 5% of the radius).
TEST(ChainBounds, ConeTestNeverCullsABoxWhereTheSphereIsSeen) {
  std::mt19937 rng(7);
  int configurations = 0, boxes = 0;
  for (int s = 0; configurations < 1000 && s < 4000; ++s) {
    RandomSceneOptions o;
    o.spheres = 3 + s % 8;
    o.orthographic = s % 5 == 4;
    const Scene scene = s % 3 == 0 ? test::tight_cluster(0.01 + 0.01 * (s % 5), 500 + s, 256) : random_scene(500 + s, o);
    const Camera cam(scene);
    const int n = int(scene.spheres.size());
    std::uniform_int_distribution<int> pick(0, n - 1);
    std::uniform_real_distribution<double> ux(-cam.half_width(), cam.half_width()), uy(-cam.half_height(), cam.half_height());
    std::uniform_real_distribution<double> u01(0, 1), usize(-4, -0.5);
    std::vector<int> chain;
    const int len = std::uniform_int_distribution<int>(0, 4)(rng);
    for (int k = 0; k < len; ++k) {
      int c;
      do c = pick(rng);
      while (!chain.empty() && c == chain.back());
      chain.push_back(c);
    }
    std::reverse(chain.begin(), chain.end());
    int x;
    do x = pick(rng);
    while (!chain.empty() && x == chain.front());
    const ChainBounds bounds(scene, cam, chain);
    const ExtendedChain exact(scene, cam, chain);
    Vec2 seen;
    bool found = false;
    for (int t = 0; t < 3000 && !found; ++t) {
      const Vec2 p{ux(rng), uy(rng)};
      bool exists;
      const Ray ray = exact.ray(p, &exists);
      if (exists && exact.gap(ray, x) < 0) seen = p, found = true;
    }
    if (!found) continue;
    ++configurations;
    for (int b = 0; b < 10; ++b, ++boxes) {
      const double size = std::pow(10.0, usize(rng)) * cam.half_height();
      const double x0 = seen.x - u01(rng) * size, y0 = seen.y - u01(rng) * size;
      const BundleCone cone = bounds.cone(bounds.cell(x0, y0, x0 + size, y0 + size));
      ASSERT_TRUE(bounds.may_reach(cone, x)) << "culled a box where the sphere is seen: scene seed " << 500 + s
                                             << ", chain length " << chain.size() << ", box size " << size;
    }
  }
  EXPECT_EQ(configurations, 1000);
  std::printf("%d configurations, %d boxes around seen points\n", configurations, boxes);
}

}  // namespace
}  // namespace catoptric
