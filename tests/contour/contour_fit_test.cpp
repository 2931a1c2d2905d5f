// Fitted Bezier chains against the independent oracle: every sample of every cubic within eps
// of the true outline (located by bisection along the cubic's normal) for eps = 1e-3, 1e-4, 1e-5
// of the image height; joints continuous and G1 where the outline is smooth.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "core/bezier_fit.hpp"
#include "contour/contour_trace.hpp"
#include "contour_oracle.hpp"
#include "scene/scene_load.hpp"
#include "test_support.hpp"

namespace catoptric {
namespace {

TEST(ContourFit, CubicsWithinEpsOfTheOracleOutline) {
  const Scene scene = load_scene_file(test::source_path("samples/two-spheres.json")).scene;
  const test::Tracer oracle = test::oracle_for(scene);
  const double H = 2 * oracle.basis().h;
  for (const char* s : {"A", "BA", "ABA", "BAB"}) {
    const std::vector<int> str = parse_reflection_string(scene, s);
    const ReflectionField field(scene, str);
    size_t previous_segments = 0;
    for (double eps_rel : {1e-3, 1e-4, 1e-5}) {
      SCOPED_TRACE(std::string(s) + " eps " + std::to_string(eps_rel));
      ContourOptions opt;
      opt.eps = eps_rel * H;
      opt.min_feature = 1e-3 * H;  // finding is not under test here
      const ContourResult r = trace_contours(field, opt);
      ASSERT_EQ(r.contours.size(), 1u);
      const CubicChain& chain = r.contours[0].component.beziers;
      ASSERT_FALSE(chain.empty());
      double worst = 0;
      int unresolved = 0;
      for (const Cubic& c : chain)
        for (int i = 0; i <= 64; ++i) {
          const double t = i / 64.0;
          const Vec2 d = c.derivative(t);
          const Vec2 n = normalize(Vec2(d.y, -d.x));
          // Smallest bracket that shows a crossing gives the nearest one.
          double off = NAN;
          for (double reach = 1e-12 * H; reach < 20 * opt.eps && std::isnan(off); reach *= 4)
            off = test::boundary_offset(oracle, str, c.eval(t), n, reach);
          if (std::isnan(off))
            ++unresolved;
          else
            worst = std::max(worst, std::abs(off));
        }
      // Distance along the normal exceeds the nearest distance only to second order: 2 %.
      EXPECT_LE(worst, 1.02 * opt.eps);
      EXPECT_EQ(unresolved, 0);
      for (size_t i = 0; i < chain.size(); ++i) {
        const Cubic& a = chain[i];
        const Cubic& b = chain[(i + 1) % chain.size()];
        EXPECT_LT(length(a.p[3] - b.p[0]), 1e-15 * H);
        const Vec2 ta = normalize(a.p[3] - a.p[2]), tb = normalize(b.p[1] - b.p[0]);
        EXPECT_GT(dot(ta, tb), std::cos(1e-6)) << "G1 broken at joint " << i;
      }
      EXPECT_GE(chain.size(), previous_segments);  // finer tolerance never needs fewer
      previous_segments = chain.size();
      std::printf("%-4s eps %.0e: %zu cubics, worst %.3e of eps\n", s, eps_rel, chain.size(),
                  worst / opt.eps);
    }
  }
}

// The fitter alone on a circle, with an exact projection: error within eps, closed, G1, and
// splitting at declared corners (a half-disc: arc plus diameter).
TEST(ContourFit, CircleAndHalfDiscWithExactProjection) {
  const double R = 2.0;
  auto on_circle = [&](Vec2 p) { return R * normalize(p); };
  std::vector<Vec2> pts;
  for (int i = 0; i < 12; ++i) {
    const double a = 2 * M_PI * i / 12;
    pts.push_back(R * Vec2(std::cos(a), std::sin(a)));
  }
  for (double eps : {1e-3, 1e-6, 1e-9}) {
    const CubicChain c = fit_cubic_chain(pts, true, eps, on_circle);
    double worst = 0;  // exact distance to the circle, not through the callback
    for (const Cubic& q : c)
      for (int i = 0; i <= 100; ++i)
        worst = std::max(worst, std::abs(length(q.eval(i / 100.0)) - R));
    EXPECT_LE(worst, eps * 1.001) << eps;
    EXPECT_LT(length(c.back().p[3] - c.front().p[0]), 1e-12);
  }
  // Half disc y >= 0: arc from (R,0) to (-R,0), then the diameter back; corners at both ends.
  std::vector<Vec2> half;
  for (int i = 0; i <= 8; ++i)
    half.push_back(R * Vec2(std::cos(M_PI * i / 8), std::sin(M_PI * i / 8)));
  for (int i = 1; i < 4; ++i) half.push_back(Vec2(-R + 2 * R * i / 4, 0));
  auto on_half = [&](Vec2 p) {
    const Vec2 a = R * normalize(p), b(std::clamp(p.x, -R, R), 0);
    return (p.y > 0 && length(a - p) < length(b - p)) ? a : b;
  };
  const CubicChain c = fit_cubic_chain(half, true, 1e-6, on_half, {0, 8});
  double worst = 0;
  for (const Cubic& q : c)
    for (int i = 0; i <= 100; ++i) {
      const Vec2 p = q.eval(i / 100.0);
      worst = std::max(worst, std::min(std::abs(length(p) - R), std::abs(p.y)));
    }
  EXPECT_LE(worst, 1e-6);
  // The corner at (R, 0) is kept: the tangents either side are perpendicular.
  const Vec2 in = normalize(c.back().p[3] - c.back().p[2]),
             out = normalize(c.front().p[1] - c.front().p[0]);
  EXPECT_NEAR(dot(in, out), 0.0, 1e-3);
}

// The fit that takes each cubic as far as it can go (`fewest`, the forest's shared chains)
// against the one that splits at the middle point: on ellipse arcs (unevenly spaced points on
// curves of varying curvature, an exact projection by dense search and Newton steps) both stay
// within eps of the ellipse, measured independently of the fitter's own samples, and the
// fewest takes fewer cubics in all. (Not on every arc: the furthest reach from each start is not
// always the fewest in all, since where a cubic ends fixes the next one's tangent.)
TEST(ContourFit, FewestCubicsStayWithinEpsAndTakeFewer) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  size_t fewest_total = 0, split_total = 0;
  int more = 0;  // arcs the fewest way took more cubics for
  for (int trial = 0; trial < 200; ++trial) {
    const double a = 0.2 + u(rng), b = 0.2 + u(rng), t0 = 2 * M_PI * u(rng),
                 span = 0.5 + 2.5 * u(rng);
    const auto at = [&](double t) { return Vec2(a * std::cos(t), b * std::sin(t)); };
    // The nearest point of the arc's ellipse: the closest of 256 parameters, then Newton on
    // (E(t) - p) . E'(t).
    const auto nearest = [&](Vec2 p) {
      double best = t0, d_best = INFINITY;
      for (int k = 0; k <= 256; ++k) {
        const double t = t0 - 0.2 + (span + 0.4) * k / 256, d = length(at(t) - p);
        if (d < d_best) best = t, d_best = d;
      }
      for (int k = 0; k < 8; ++k) {
        const Vec2 e = at(best) - p, d1(-a * std::sin(best), b * std::cos(best)), d2 = -at(best);
        const double den = dot(d1, d1) + dot(e, d2);
        if (den > 0) best -= dot(e, d1) / den;
      }
      return at(best);
    };
    std::vector<Vec2> pts;
    for (double t = t0; t < t0 + span; t += (0.2 + u(rng)) * 0.05) pts.push_back(at(t));
    pts.push_back(at(t0 + span));
    const double eps = std::pow(10.0, -3 - 3 * u(rng));
    const CubicChain split = fit_cubic_chain(pts, false, eps, nearest, {}, false);
    const CubicChain fewest = fit_cubic_chain(pts, false, eps, nearest, {}, true);
    for (const CubicChain* chain : {&split, &fewest}) {
      double worst = 0;
      for (const Cubic& c : *chain)
        for (int i = 0; i <= 64; ++i)
          worst = std::max(worst, length(nearest(c.eval(i / 64.0)) - c.eval(i / 64.0)));
      EXPECT_LE(worst, 1.01 * eps) << trial << (chain == &fewest ? " fewest" : " split");
      EXPECT_LT(length(chain->front().p[0] - pts.front()), 1e-12) << trial;
      EXPECT_LT(length(chain->back().p[3] - pts.back()), 1e-12) << trial;
    }
    more += fewest.size() > split.size();
    fewest_total += fewest.size(), split_total += split.size();
  }
  std::printf(
      "  ellipse arcs: %zu cubics fitted the fewest way, %zu split at the middle; %d of 200 arcs "
      "took more\n",
      fewest_total, split_total, more);
  EXPECT_LT(double(fewest_total), 0.9 * double(split_total));
  EXPECT_LE(more, 10);
}

}  // namespace
}  // namespace catoptric
