// The level-1 contour of S in O by the rotating-plane method (src/reflect/level1) and by the
// spline approximation (src/reflect/spline) against the reference ray tracer
// (tests/reflect/level1_oracle.hpp, bisection along lines crossing the contour):
//  - every case of the analysis, on a configuration that exercises it;
//  - contour points within 1e-9 of the image height of the traced boundary;
//  - Bezier chains within eps = 1e-3, 1e-4, 1e-5 of the image height (40 samples per cubic,
//    each measured along the cubic's normal to the traced boundary);
//  - the stability configurations of geometry-notes section 5, each one named test that
//    prints "accurate", "degraded (measured error)" or "fails (diagnostic)".
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "level1_oracle.hpp"
#include "reflect/level1.hpp"
#include "reflect/spline.hpp"

namespace catoptric {
namespace {

using test::Level1Oracle;

Sphere sphere(Vec3 c, double r) {
  Sphere s;
  s.center = c;
  s.radius = r;
  s.color = {0.5, 0.5, 0.5};
  return s;
}

Scene camera(Vec3 eye, Vec3 look = {0, 0, 0}, double fov = 40) {
  Scene s;
  s.camera.eye = eye;
  s.camera.look_at = look;
  s.camera.fov_deg = fov;
  s.width = 640;
  s.height = 480;
  return s;
}

Scene orthographic(Vec3 eye, double height) {
  Scene s = camera(eye);
  s.camera.projection = Projection::kOrthographic;
  s.camera.height = height;
  return s;
}

// O = sphere 0 (the mirror), S = sphere 1.
Scene pair(const Scene& cam, Sphere o, Sphere s) {
  return test::two_sphere_scene(cam, o, s);
}

const Scene kCam = camera({0, 0, 10});
const Sphere kO = sphere({0, 0, 0}, 1);

// ---------------------------------------------------------------------------------------

struct Measure {
  Level1Case configuration;
  size_t loops = 0, points = 0, cubics = 0, corners = 0;
  double point_err = 0;  // fraction of the image height
  double chain_err = 0;  // fraction of eps
  double coverage = 0;   // contour points to chain, fraction of eps
  int unchecked_points = 0, unchecked_samples = 0;
  bool touches = false;
  std::vector<std::string> diagnostics;
};

Measure measure_numerical(const Scene& two, double eps_frac) {
  const Level1Reflection g(two, 1, 0);
  const double h2 = 2 * g.camera().half_height();
  Level1Options opt;
  opt.eps = eps_frac * h2;
  const Level1Result r = level1_numerical(g, opt);
  const Level1Oracle oracle(two);
  Measure m;
  m.configuration = r.configuration;
  m.diagnostics = r.diagnostics;
  m.loops = r.loops.size();
  for (const Level1Loop& lp : r.loops) {
    m.points += lp.component.points.size();
    m.cubics += lp.component.beziers.size();
    m.corners += lp.corners.size();
    m.touches |= lp.component.touches_parent_boundary;
    const auto pe = test::point_error(oracle, lp.component.points, 1e-3 * h2);
    const auto ce =
        test::chain_error(oracle, lp.component.beziers, 40, 20 * opt.eps, 0.5 * opt.eps);
    m.point_err = std::max(m.point_err, pe.max / h2);
    m.chain_err = std::max(m.chain_err, ce.max / opt.eps);
    m.coverage = std::max(
        m.coverage, test::coverage_error(lp.component.points, lp.component.beziers) / opt.eps);
    m.unchecked_points += pe.skipped;
    m.unchecked_samples += ce.skipped;
  }
  return m;
}

struct SplineMeasure {
  bool ok = false;
  std::string diagnostic;
  size_t cubics = 0, mirror_points = 0;
  double chain_err = 0;  // fraction of eps, by the oracle
  double coverage = 0;   // numerical algorithm's contour points to the chain, fraction of eps
  int unchecked = 0;
};

SplineMeasure measure_spline(const Scene& two, double eps_frac, bool tangents) {
  const Level1Reflection g(two, 1, 0);
  const double h2 = 2 * g.camera().half_height();
  SplineOptions opt;
  opt.eps = eps_frac * h2;
  opt.reflect_tangents = tangents;
  const SplineResult r = level1_spline(g, opt);
  SplineMeasure m;
  m.ok = r.ok;
  m.diagnostic = r.diagnostic;
  if (!r.ok) return m;
  const Level1Oracle oracle(two);
  const auto ce = test::chain_error(oracle, r.component.beziers, 40, 20 * opt.eps, 0.5 * opt.eps);
  m.cubics = r.component.beziers.size();
  m.mirror_points = r.mirror_point_calls;
  m.chain_err = ce.max / opt.eps;
  m.unchecked = ce.skipped;
  Level1Options lo;
  lo.eps = opt.eps;
  lo.fit_beziers = false;
  const Level1Result nr = level1_numerical(g, lo);
  if (!nr.loops.empty())
    m.coverage = test::coverage_error(nr.loops[0].component.points, r.component.beziers) / opt.eps;
  return m;
}

// The verdict of a stability configuration: accurate when the points are within 1e-9 of the
// image height and the chain within eps; degraded when within 1e-6 / 2 eps; else fails.
std::string verdict(const Measure& m) {
  char buf[160];
  if (m.loops == 0) return "fails (no contour)";
  const double chain = std::max(m.chain_err, m.coverage);
  if (m.point_err <= 1e-9 && chain <= 1.0) return "accurate";
  std::snprintf(buf, sizeof buf, "%s (points %.2g h, chain %.2g eps)",
                m.point_err <= 1e-6 && chain <= 2.0 ? "degraded" : "fails", m.point_err, chain);
  return buf;
}

void report(const char* name, const Measure& m, const SplineMeasure* sp = nullptr) {
  std::printf(
      "[%s] %s: %s, %zu loop(s), %zu points, %zu cubics, %zu corners; points %.2g h "
      "(%d unchecked), chain %.2g eps (%d unchecked), coverage %.2g eps\n",
      name, verdict(m).c_str(), level1_case_name(m.configuration), m.loops, m.points, m.cubics,
      m.corners, m.point_err, m.unchecked_points, m.chain_err, m.unchecked_samples, m.coverage);
  for (const std::string& d : m.diagnostics) std::printf("    diagnostic: %s\n", d.c_str());
  if (sp) {
    if (sp->ok)
      std::printf(
          "    spline: %zu cubics, chain %.2g eps (%d unchecked), coverage %.2g eps, %zu "
          "mirror points\n",
          sp->cubics, sp->chain_err, sp->unchecked, sp->coverage, sp->mirror_points);
    else
      std::printf("    spline: fails: %s\n", sp->diagnostic.c_str());
  }
}

void expect_accurate(const Measure& m) {
  EXPECT_GT(m.loops, 0u);
  EXPECT_LE(m.point_err, 1e-9);
  EXPECT_LE(m.chain_err, 1.0);
  EXPECT_LE(m.coverage, 1.0);
  EXPECT_TRUE(m.diagnostics.empty());
}

// ---------------------------------------------------------------------------------------
// Every case of the analysis.

struct CaseRow {
  const char* name;
  Scene scene;
  Level1Case expected;
  size_t loops;
  bool touches_outline;
};

std::vector<CaseRow> case_table() {
  return {
      {"clear", pair(kCam, kO, sphere({2.2, 0.6, 1.0}, 0.7)), Level1Case::kClear, 1, false},
      {"reaches outline", pair(kCam, kO, sphere({1.3, 0.3, -2.5}, 0.8)),
       Level1Case::kReachesOutline, 1, true},
      {"contains axis (S behind the eye)", pair(kCam, kO, sphere({0.4, 0.3, 14}, 1.0)),
       Level1Case::kContainsAxis, 1, false},
      {"contains axis (S between eye and O)", pair(kCam, kO, sphere({0.3, -0.2, 5}, 1.0)),
       Level1Case::kContainsAxis, 1, false},
      {"crescent", pair(kCam, kO, sphere({0.6, 0.2, -4}, 1.5)), Level1Case::kCrescent, 1, true},
      {"annulus", pair(kCam, kO, sphere({0.1, 0.05, -4}, 2.0)), Level1Case::kAnnulus, 2, true},
      {"in shadow on the axis", pair(kCam, kO, sphere({0.05, 0, -4}, 0.5)), Level1Case::kInShadow,
       0, false},
      {"in shadow off the axis", pair(kCam, kO, sphere({0.9, 0, -4}, 0.3)),
       Level1Case::kUnreachable, 0, false},
  };
}

TEST(Level1Numerical, EveryCaseMatchesTheTracer) {
  for (const CaseRow& row : case_table()) {
    SCOPED_TRACE(row.name);
    const Measure m = measure_numerical(row.scene, 1e-4);
    report(row.name, m);
    EXPECT_EQ(m.configuration, row.expected);
    EXPECT_EQ(m.loops, row.loops);
    EXPECT_EQ(m.touches, row.touches_outline);
    if (row.loops == 0) continue;
    expect_accurate(m);
    EXPECT_LT(m.unchecked_points, int(m.points / 20) + 3);  // corners only
  }
}

TEST(Level1Numerical, EmptyCasesReallyAreEmpty) {
  // No tracer sample on a grid over O's image is in the region.
  for (const CaseRow& row : case_table()) {
    if (row.loops) continue;
    SCOPED_TRACE(row.name);
    const Level1Oracle oracle(row.scene);
    int inside = 0;
    for (int j = 0; j < 200; ++j)
      for (int i = 0; i < 200; ++i)
        inside += oracle.classify({-0.12 + 0.24 * i / 199, -0.12 + 0.24 * j / 199});
    EXPECT_EQ(inside, 0);
  }
}

TEST(Level1Numerical, BeziersWithinEps) {
  // eps = 1e-3, 1e-4, 1e-5 of the image height, every case with a contour.
  std::printf("numerical algorithm, cubics per contour vs eps (image-height fractions):\n");
  for (const CaseRow& row : case_table()) {
    if (!row.loops) continue;
    for (double e : {1e-3, 1e-4, 1e-5}) {
      SCOPED_TRACE(std::string(row.name) + " eps " + std::to_string(e));
      const Measure m = measure_numerical(row.scene, e);
      std::printf("  %-38s eps %.0e: %3zu cubics, chain error %.3f eps, coverage %.3f eps\n",
                  row.name, e, m.cubics, m.chain_err, m.coverage);
      EXPECT_LE(m.chain_err, 1.0);
      EXPECT_LE(m.coverage, 1.0);
      EXPECT_LE(m.point_err, 1e-9);
    }
  }
}

TEST(Level1Spline, BeziersWithinEps) {
  std::printf("spline approximation, cubics per contour vs eps:\n");
  for (const CaseRow& row : case_table()) {
    if (!row.loops) continue;
    for (bool tangents : {false, true}) {
      for (double e : {1e-3, 1e-4, 1e-5}) {
        SCOPED_TRACE(std::string(row.name) + (tangents ? " tangents" : " control points"));
        const SplineMeasure m = measure_spline(row.scene, e, tangents);
        if (row.touches_outline) {
          // Not handled: a clear diagnostic instead of a wrong contour.
          EXPECT_FALSE(m.ok);
          EXPECT_NE(m.diagnostic.find("outline"), std::string::npos);
          if (e == 1e-3 && !tangents)
            std::printf("  %-38s fails: %s\n", row.name, m.diagnostic.c_str());
          continue;
        }
        ASSERT_TRUE(m.ok) << m.diagnostic;
        std::printf(
            "  %-38s %-14s eps %.0e: %3zu cubics, chain error %.3f eps, coverage "
            "%.3f eps, %5zu mirror points\n",
            row.name, tangents ? "tangents" : "control points", e, m.cubics, m.chain_err,
            m.coverage, m.mirror_points);
        EXPECT_LE(m.chain_err, 1.0);
        EXPECT_LE(m.coverage, 1.0);
        EXPECT_EQ(m.unchecked, 0);
      }
    }
  }
}

TEST(Level1Numerical, SplineAndNumericalAgree) {
  // The spline chain's key points lie on the numerical algorithm's contour (refined through
  // refine_level1_contour_point, which is the rotating-plane solve).
  const Scene two = case_table()[0].scene;
  const Level1Reflection g(two, 1, 0);
  SplineOptions so;
  so.eps = 1e-5 * 2 * g.camera().half_height();
  const SplineResult sr = level1_spline(g, so);
  ASSERT_TRUE(sr.ok);
  double worst = 0;
  for (const Vec2& p : sr.component.points)
    worst = std::max(worst, length(refine_level1_contour_point(g, p) - p));
  EXPECT_LT(worst / (2 * g.camera().half_height()), 1e-12);
}

TEST(Level1Numerical, RefineContourPoint) {
  // Contour points pushed off along the line through the axis image come back to the
  // same point; points of O's outline stay on it.
  for (const CaseRow& row : case_table()) {
    if (!row.loops) continue;
    SCOPED_TRACE(row.name);
    const Level1Reflection g(row.scene, 1, 0);
    const double h2 = 2 * g.camera().half_height();
    Level1Options opt;
    opt.eps = 1e-4 * h2;
    opt.fit_beziers = false;
    const Level1Result r = level1_numerical(g, opt);
    const Vec2 o = g.axis_image();
    const Level1Oracle oracle(row.scene);
    const double push = 1e-5 * h2;
    double worst = 0, worst_on = 0;
    int tried = 0;
    for (const Level1Loop& lp : r.loops) {
      const auto& pts = lp.component.points;
      for (size_t i = 0; i < pts.size(); i += 3) {
        const Vec2 dir = pts[i] - o;
        if (length(dir) < 1e-6 * h2) continue;
        const Vec2 q = pts[i] + push * dir / length(dir);
        const Vec2 back = refine_level1_contour_point(g, q);
        if (back == q) continue;  // the plane through q holds no contour point (an end)
        ++tried;
        // Back on the contour (oracle), and at the same point unless another contour point
        // of that plane is nearer to q (at a crescent's tips the two ends are that close).
        const Vec2 t = pts[(i + 1) % pts.size()] - pts[(i + pts.size() - 1) % pts.size()];
        const double on = oracle.distance_along(back, Vec2(-t.y, t.x) / length(t), 1e-3 * h2);
        if (on >= 0) worst_on = std::max(worst_on, on);
        if (length(back - q) < length(pts[i] - q) - 1e-12 * h2) continue;
        worst = std::max(worst, length(back - pts[i]));
      }
    }
    EXPECT_GT(tried, 3);
    EXPECT_LT(worst / h2, 1e-12);
    EXPECT_LT(worst_on / h2, 1e-12);
  }
}

TEST(Level1Numerical, SharedInterface) {
  const Scene two = case_table()[4].scene;  // crescent
  const double eps = 1e-4 * 2 * Camera(two).half_height();
  const std::vector<ContourComponent> cs = level1_contour_numerical(two, 1, 0, eps);
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_TRUE(cs[0].touches_parent_boundary);
  EXPECT_GT(cs[0].points.size(), 16u);
  ASSERT_FALSE(cs[0].beziers.empty());
  // A closed chain: every cubic starts where the previous one ended.
  for (size_t i = 0; i < cs[0].beziers.size(); ++i)
    EXPECT_EQ(cs[0].beziers[i].p[0],
              cs[0].beziers[(i + cs[0].beziers.size() - 1) % cs[0].beziers.size()].p[3]);
  const std::vector<ContourComponent> sp = level1_contour_spline(case_table()[0].scene, 1, 0, eps);
  ASSERT_EQ(sp.size(), 1u);
  EXPECT_FALSE(sp[0].touches_parent_boundary);
}

// ---------------------------------------------------------------------------------------
// Stability configurations (geometry-notes section 5): one named test each.

// One stability configuration: the numerical algorithm must give `expected` accurately; the
// spline method (reflected tangents) must be within eps where it applies and refuse otherwise.
Measure stability(const char* name, const Scene& two, Level1Case expected, bool spline_applies,
                  double eps_frac = 1e-4) {
  const Measure m = measure_numerical(two, eps_frac);
  const SplineMeasure sp = measure_spline(two, eps_frac, true);
  report(name, m, &sp);
  EXPECT_EQ(m.configuration, expected);
  expect_accurate(m);
  EXPECT_EQ(sp.ok, spline_applies) << sp.diagnostic;
  if (sp.ok) {
    EXPECT_LE(sp.chain_err, 1.0);
    EXPECT_LE(sp.coverage, 1.0);
  }
  return m;
}

TEST(Level1Stability, NearTouchingSpheres) {
  const Vec3 dir = normalize(Vec3(1, 0.4, 0.6));
  stability("near-touching spheres (gap 1e-6)", pair(kCam, kO, sphere(dir * (1.5 + 1e-6), 0.5)),
            Level1Case::kClear, true);
}

// S placed next to the rim ray of the half-plane phi = 0: the ray grazing O's outline there
// passes S's centre at distance rho + gap.
Scene grazing_scene(double gap) {
  const double th = std::acos(0.1);
  const Vec3 rim(std::sin(th), 0, std::cos(th));
  const Vec3 d = normalize(rim - Vec3(0, 0, 10));
  const double rho = 0.5;
  return pair(kCam, kO, sphere(rim + 3.0 * d + (rho + gap) * rim, rho));
}

TEST(Level1Stability, GrazingRaysAtTheRimJustMissing) {
  stability("grazing rim ray, misses S by 1e-9", grazing_scene(1e-9), Level1Case::kClear, true);
}

TEST(Level1Stability, GrazingRaysAtTheRimJustHitting) {
  // The spline method refuses outline contact.
  stability("grazing rim ray, enters S by 1e-9", grazing_scene(-1e-9), Level1Case::kReachesOutline,
            false);
}

TEST(Level1Stability, CentreOnTheAxisBehindTheEye) {
  stability("S's centre on the axis, behind the eye", pair(kCam, kO, sphere({0, 0, 14}, 1.0)),
            Level1Case::kContainsAxis, true);
}

TEST(Level1Stability, CentreOnTheAxisBetweenEyeAndMirror) {
  stability("S's centre on the axis, between eye and O", pair(kCam, kO, sphere({0, 0, 5}, 1.0)),
            Level1Case::kContainsAxis, true);
}

TEST(Level1Stability, CentreOnTheAxisBehindTheMirror) {
  const Measure m = stability("S's centre on the axis, behind O (annulus)",
                              pair(kCam, kO, sphere({0, 0, -4}, 2.0)), Level1Case::kAnnulus, false);
  EXPECT_EQ(m.loops, 2u);
}

TEST(Level1Stability, CentreNearTheAxis) {
  // delta = 1e-9: planes by phi, nothing special.
  stability("S's centre 1e-9 off the axis", pair(kCam, kO, sphere({1e-9, 0, 14}, 1.0)),
            Level1Case::kContainsAxis, true);
}

TEST(Level1Stability, AxisTangentToS) {
  // delta = rho (1 +- 1e-9): the switch between the two parameterisations.
  stability("axis passes 1e-9 outside S", pair(kCam, kO, sphere({1 + 1e-9, 0, 5}, 1.0)),
            Level1Case::kClear, true);
  stability("axis passes 1e-9 inside S", pair(kCam, kO, sphere({1 - 1e-9, 0, 5}, 1.0)),
            Level1Case::kContainsAxis, true);
}

TEST(Level1Stability, SubPixelReflection) {
  // S of radius 1e-3 far to the side: its reflection is about 1e-5 of the image height.
  stability("sub-pixel reflection (eps 1e-6 h)", pair(kCam, kO, sphere({15, 4, 2}, 1e-3)),
            Level1Case::kClear, true, 1e-6);
}

void scale_test(double s, const char* name) {
  // The crescent has every piece kind; the clear case is where the spline method applies.
  stability(name, scaled_scene(case_table()[4].scene, s), Level1Case::kCrescent, false);
  const Scene clear = scaled_scene(case_table()[0].scene, s);
  stability(name, clear, Level1Case::kClear, true);
  // The picture must not change with the scale: same contour points.
  const Level1Reflection g1(case_table()[0].scene, 1, 0), gs(clear, 1, 0);
  Level1Options opt;
  opt.eps = 1e-4 * 2 * g1.camera().half_height();
  opt.fit_beziers = false;
  const Level1Result r1 = level1_numerical(g1, opt), rs = level1_numerical(gs, opt);
  ASSERT_EQ(r1.loops.size(), rs.loops.size());
  ASSERT_EQ(r1.loops[0].component.points.size(), rs.loops[0].component.points.size());
  double worst = 0;
  for (size_t i = 0; i < r1.loops[0].component.points.size(); ++i)
    worst =
        std::max(worst, length(r1.loops[0].component.points[i] - rs.loops[0].component.points[i]));
  std::printf("    largest point difference from scale 1: %.2g of the image height\n",
              worst / (2 * g1.camera().half_height()));
  EXPECT_LT(worst, 1e-12);
}

TEST(Level1Stability, Scale1e_6) {
  scale_test(1e-6, "scale 1e-6");
}
TEST(Level1Stability, Scale1e6) {
  scale_test(1e6, "scale 1e6");
}

TEST(Level1Stability, FarEye) {
  const double dist = 1e6;
  const Scene cam = camera({0, 0, dist}, {0, 0, 0}, 2 * std::atan(3.0 / dist) * 180 / M_PI);
  stability("far eye (1e6), clear", pair(cam, kO, sphere({2.2, 0.6, 1.0}, 0.7)), Level1Case::kClear,
            true);
  stability("far eye (1e6), crescent", pair(cam, kO, sphere({0.6, 0.2, -4}, 1.5)),
            Level1Case::kCrescent, false);
}

TEST(Level1Stability, Orthographic) {
  const Scene cam = orthographic({0, 0, 10}, 6.0);
  stability("orthographic, clear", pair(cam, kO, sphere({2.2, 0.6, 1.0}, 0.7)), Level1Case::kClear,
            true);
  stability("orthographic, crescent", pair(cam, kO, sphere({0.6, 0.2, -4}, 1.5)),
            Level1Case::kCrescent, false);
  stability("orthographic, annulus", pair(cam, kO, sphere({0.1, 0.05, -4}, 2.0)),
            Level1Case::kAnnulus, false);
}

TEST(Level1Stability, EyeNearTheMirror) {
  // The eye 0.02 radii from O's surface: the visible cap is 11 degrees wide.
  stability("eye near the mirror",
            pair(camera({0, 0, 1.02}, {0, 0, 0}, 170), kO, sphere({2.0, 0.5, 1.5}, 0.6)),
            Level1Case::kClear, true);
}

TEST(Level1Stability, EyeNearTheReflectedSphere) {
  // The eye 0.05 from S's surface (S beside the line of sight to O).
  stability("eye near the reflected sphere", pair(kCam, kO, sphere({0.9, 0.0, 9.6}, 0.85)),
            Level1Case::kClear, true);
}

}  // namespace
}  // namespace catoptric
