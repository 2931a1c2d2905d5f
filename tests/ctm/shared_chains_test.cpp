// The shared chains' fit against the curves their polygons were traced from
// (methods/ctm/shared_chains.hpp): arcs of circles as the tracer gives them (vertices on the
// curve, chords cutting inside it by up to their sagitta), fitted with and without the chords
// bowed out to their curves, measured against the circles themselves.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "forest/forest.hpp"
#include "methods/ctm/shared_chains.hpp"
#include "region/region.hpp"

namespace catoptric {
namespace {

Vec2 on_grid(const Grid& g, Vec2 p) {
  return {g.to_plane(g.to_fixed(p.x)), g.to_plane(g.to_fixed(p.y))};
}

// A circle's arc over angles [a0, a1] inside (0, pi) (so x-monotone, its ends no x-extrema),
// with chords of sagittas up to `sagitta` at uneven steps as a tracer's, closed below the arc
// by a corner at each end (the chain is the arc alone).
Polygon arc_loop(const Grid& g, Vec2 c, double r, double a0, double a1, double sagitta,
                 std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.3, 1.0);
  const double most = 2 * std::acos(1 - sagitta / r);  // the angle of a chord of that sagitta
  Polygon p;
  for (double a = a1; a > a0; a -= u(rng) * most)
    p.push_back(on_grid(g, c + r * Vec2(std::cos(a), std::sin(a))));
  p.push_back(on_grid(g, c + r * Vec2(std::cos(a0), std::sin(a0))));
  p.push_back(on_grid(g, c + Vec2(r * std::cos(a0), -r)));
  p.push_back(on_grid(g, c + Vec2(r * std::cos(a1), -r)));
  return p;  // counter-clockwise: the arc from a1 down to a0 runs right to left on top
}

// A circle and the angles of an arc of it for arc_loop: radii from 20 to 1500 times the tests'
// tolerance, arcs from 0.5 to 2.7 radians.
struct RandomArc {
  Vec2 c;
  double r, a0, a1;
};
RandomArc random_arc(std::mt19937& rng) {
  std::uniform_real_distribution<double> radius(0.004, 0.3), centre(-0.3, 0.3), angle(0.2, 1.3);
  RandomArc a;
  a.c = {centre(rng), centre(rng)};
  a.r = radius(rng);
  a.a0 = angle(rng);
  a.a1 = M_PI - angle(rng);
  return a;
}

struct ArcFit {
  double worst = 0;  // the largest distance from the circle
  size_t cubics = 0;
};

// The fitted chain that lies on the arc, sampled against the circle.
ArcFit arc_fit(const SharedChains& s, Vec2 c, double r, double y_above) {
  ArcFit f;
  for (const std::vector<forest::Bezier>& chain : s.chains()) {
    if (chain.front().p[0].y <= y_above || chain.back().p[3].y <= y_above) continue;
    f.cubics += chain.size();
    for (const forest::Bezier& b : chain)
      for (int k = 0; k <= 32; ++k) {
        const forest::Point p = forest::bezier_point(b, k / 32.0);
        f.worst = std::max(f.worst, std::fabs(length(Vec2(p.x, p.y) - c) - r));
      }
  }
  return f;
}

// Fitted to its chords, an arc comes out within fit_tol (1.5 fit_tol after the x-monotone
// clamp) of the chords, and so up to that plus their sagitta from the circle, and the fit spends
// cubics on following the chords. Fitted to the chords bowed out by their estimated sagitta, it
// is within the fit's own bound of the circle itself, with no more cubics (measured: 2 to 5
// cubics where the chords took 4 to 17, and the worst point a third closer).
TEST(SharedChains, BowedChordsFitTheArcsTheyWereTracedFrom) {
  std::mt19937 rng(7);
  const Grid g(0.5);
  const double tol = 2e-4, sagitta = tol / 4, fit_tol = tol / 4;
  double worst_chords = 0, worst_bowed = 0;
  size_t cubics_chords = 0, cubics_bowed = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const auto [c, r, a0, a1] = random_arc(rng);
    const Polygon loop = arc_loop(g, c, r, a0, a1, sagitta, rng);
    SharedChains chords(g, fit_tol), bowed(g, fit_tol, sagitta);
    chords.add_loops({loop});
    bowed.add_loops({loop});
    chords.build(1);
    bowed.build(1);
    const double y_above = c.y + 0.5 * r * std::min(std::sin(a0), std::sin(a1));
    const ArcFit a = arc_fit(chords, c, r, y_above), b = arc_fit(bowed, c, r, y_above);
    ASSERT_GT(a.cubics, 0u) << trial;
    ASSERT_GT(b.cubics, 0u) << trial;
    EXPECT_LE(b.worst, 1.5 * fit_tol + 0.1 * sagitta) << trial << " r/tol " << r / tol;
    EXPECT_LE(b.cubics, a.cubics) << trial << " r/tol " << r / tol;
    worst_chords += a.worst, worst_bowed += b.worst, cubics_chords += a.cubics,
        cubics_bowed += b.cubics;
  }
  std::printf(
      "  fitted to the chords: %zu cubics, worst distance %.2f sagittas on average; bowed: %zu, "
      "%.2f\n",
      cubics_chords, worst_chords / 300 / sagitta, cubics_bowed, worst_bowed / 300 / sagitta);
  EXPECT_LT(cubics_bowed, cubics_chords / 2);
  EXPECT_LT(worst_bowed, 0.8 * worst_chords);
}

// The mean signed distance of the fitted chain on the arc from the circle (outside positive),
// weighted by length along the chain.
double mean_signed_offset(const SharedChains& s, Vec2 c, double r, double y_above) {
  double sum = 0, length_sum = 0;
  for (const std::vector<forest::Bezier>& chain : s.chains()) {
    if (chain.front().p[0].y <= y_above || chain.back().p[3].y <= y_above) continue;
    for (const forest::Bezier& b : chain)
      for (int k = 0; k < 64; ++k) {
        const forest::Point p0 = forest::bezier_point(b, k / 64.0),
                            p1 = forest::bezier_point(b, (k + 1) / 64.0);
        const forest::Point m = forest::bezier_point(b, (k + 0.5) / 64.0);
        const double dl = std::hypot(p1.x - p0.x, p1.y - p0.y);
        sum += dl * (length(Vec2(m.x, m.y) - c) - r), length_sum += dl;
      }
  }
  return length_sum > 0 ? sum / length_sum : 0;
}

// Within its tolerance a fitted cubic may still lie on one side of its arc all along. With the
// points' parameters by chord length alone the least-squares arms came out short of a convex
// arc's, so every outline ran inside its curve, on average by a fifth of the fit tolerance
// (0.013 px at the default tolerance then: a scene of small balls lost 0.6% of their area, and
// each outline pixel on a dark background showed up to 3/255 too dark). Two things now keep
// the area, each checked here: the fitter's Newton reparameterisation (core/bezier_fit.hpp),
// without which the unkept chains' mean offset was -0.21 fit tolerances, and the arms scaled to
// leave no signed area (keep_area).
TEST(SharedChains, FittedArcsKeepTheirArea) {
  std::mt19937 rng(11);
  const Grid g(0.5);
  const double tol = 2e-4, sagitta = tol / 4, fit_tol = tol / 5;
  double offset = 0, offset_unkept = 0, worst = 0;
  constexpr int kTrials = 300;
  for (int trial = 0; trial < kTrials; ++trial) {
    const auto [c, r, a0, a1] = random_arc(rng);
    SharedChains bowed(g, fit_tol, sagitta, true), unkept(g, fit_tol, sagitta);
    const Polygon loop = arc_loop(g, c, r, a0, a1, sagitta, rng);
    bowed.add_loops({loop});
    unkept.add_loops({loop});
    unkept.build(1);
    bowed.build(1);
    const double y_above = c.y + 0.5 * r * std::min(std::sin(a0), std::sin(a1));
    offset += mean_signed_offset(bowed, c, r, y_above);
    offset_unkept += mean_signed_offset(unkept, c, r, y_above);
    worst = std::max(worst, arc_fit(bowed, c, r, y_above).worst);
  }
  offset /= kTrials, offset_unkept /= kTrials;
  std::printf(
      "  mean offset from the circle %+.3f fit tolerances (%+.3f without keep_area), worst point "
      "%.2f\n",
      offset / fit_tol, offset_unkept / fit_tol, worst / fit_tol);
  EXPECT_LT(std::fabs(offset), 0.05 * fit_tol);
  EXPECT_LT(std::fabs(offset_unkept), 0.05 * fit_tol);  // the reparameterised least squares
  EXPECT_LE(worst, 1.5 * fit_tol + 0.1 * sagitta);
}

}  // namespace
}  // namespace catoptric
