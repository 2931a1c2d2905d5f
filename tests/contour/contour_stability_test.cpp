// The weak configurations of geometry-notes section 5 as tests (docs/stability.md has the full
// table): each traced, points checked against the oracle, and the scale pair compared.
#include <gtest/gtest.h>

#include "contour/contour_trace.hpp"
#include "contour_oracle.hpp"
#include "scene/scene_load.hpp"
#include "test_support.hpp"

namespace catoptric {
namespace {

Sphere ball(const char* name, Vec3 c, double r) {
  Sphere s;
  s.name = name;
  s.center = c;
  s.radius = r;
  s.color = {0.5, 0.5, 0.5};
  s.reflectance = 0.5;
  return s;
}

Scene pair_scene(Vec3 a, double ra, Vec3 b, double rb) {
  Scene s;
  s.width = 640;
  s.height = 480;
  s.spheres = {ball("A", a, ra), ball("B", b, rb)};
  return s;
}

// The largest offset of the components' points from the true outline, as a fraction of the
// image height: the oracle's rays along each point's normal find the nearest crossing.
double worst_point_offset(const Scene& scene, const std::string& string,
                          const std::vector<ContourComponent>& comps) {
  const std::vector<int> str = parse_reflection_string(scene, string);
  const test::Tracer oracle = test::oracle_for(scene);
  const double H = 2 * oracle.basis().h;
  double worst = 0;
  for (const ContourComponent& c : comps) {
    const auto& P = c.points;
    for (size_t i = 0; i < P.size(); ++i) {
      const Vec2 d = P[(i + 1) % P.size()] - P[(i + P.size() - 1) % P.size()];
      const double off =
          test::nearest_crossing(oracle, str, P[i], normalize(Vec2(d.y, -d.x)), H, 1e-4 * H);
      EXPECT_FALSE(std::isnan(off)) << "point " << i;
      if (!std::isnan(off)) worst = std::max(worst, std::abs(off) / H);
    }
  }
  return worst;
}

// Traces and checks every point against the oracle; returns the result.
ContourResult trace_checked(const Scene& scene, const std::string& string, double eps_rel,
                            double min_feature_rel = 0) {
  const std::vector<int> str = parse_reflection_string(scene, string);
  const ReflectionField field(scene, str);
  const test::Tracer oracle = test::oracle_for(scene);
  const double H = 2 * oracle.basis().h;
  ContourOptions opt;
  opt.eps = eps_rel * H;
  opt.min_feature = min_feature_rel * H;
  ContourResult r = trace_contours(field, opt);
  EXPECT_TRUE(r.diagnostics.empty()) << (r.diagnostics.empty() ? "" : r.diagnostics[0]);
  std::vector<ContourComponent> comps;
  for (const TracedContour& tc : r.contours) comps.push_back(tc.component);
  EXPECT_LT(worst_point_offset(scene, string, comps), 1e-9);
  return r;
}

TEST(ContourStability, NearTouchingSpheres) {
  const Scene s = pair_scene({-1.0000005, 0, 0}, 1, {1.0000005, 0, 0}, 1);
  EXPECT_EQ(trace_checked(s, "BA", 1e-4).contours.size(), 1u);
}

TEST(ContourStability, ReflectedCentreOnTheEyeAxisInFront) {
  // B between the eye and A on the axis: the reflection is a disc centred on A's image.
  const Scene s = pair_scene({0, 0, 0}, 1, {0, 0, 4}, 0.5);
  const ContourResult r = trace_checked(s, "BA", 1e-4);
  ASSERT_EQ(r.contours.size(), 1u);
  double rmin = 1, rmax = 0;
  for (const Vec2& p : r.contours[0].component.points) {
    rmin = std::min(rmin, length(p));
    rmax = std::max(rmax, length(p));
  }
  EXPECT_LT(rmax - rmin, 1e-12);  // a circle, by symmetry
}

TEST(ContourStability, AnnulusAtTheRimBehind) {
  // B centred behind A: a thin annulus inside A's outline, i.e. two outlines (one a hole).
  const Scene s = pair_scene({0, 0, 0}, 1, {0, 0, -4}, 1.5);
  const ContourResult r = trace_checked(s, "BA", 1e-4);
  EXPECT_EQ(r.contours.size(), 2u);
}

TEST(ContourStability, SubPixelReflectionIsFoundWithAFineLeaf) {
  const Scene s = pair_scene({0, 0, 0}, 1, {6, 3, -2}, 0.01);
  const ContourResult r = trace_checked(s, "BA", 1e-6, 1e-5);
  ASSERT_EQ(r.contours.size(), 1u);
  Box2 bb{r.contours[0].component.points[0], r.contours[0].component.points[0]};
  for (const Vec2& p : r.contours[0].component.points) {
    bb.lo = glm::min(bb.lo, p);
    bb.hi = glm::max(bb.hi, p);
  }
  const double H = 2 * Camera(s).half_height();
  EXPECT_LT((bb.hi.y - bb.lo.y) / H, 1.0 / s.height);  // below one pixel indeed
}

// Issue 12's grazing configurations: a reflection squeezed against its mirror's limb. Every
// point the tracer returns is checked against the independent oracle's rays along the local
// normal (test::nearest_crossing brackets the boundary with the oracle's own ray-sphere chain
// and bisects it), within 1e-9 of the image height. This is the trace algorithm (catoptric
// contour's default). The level-1 numerical algorithm puts the crescent's two cusp tips where
// the oracle cannot bracket the outline (a sliver below 1e-7 of the reach; docs/stability.md
// calls it degraded there and names trace as its fallback).
TEST(ContourStability, GrazingRimCrescent) {
  // B behind A, off the axis: a crescent along A's rim with cusp tips.
  const Scene s = pair_scene({0, 0, 0}, 1, {0.3, 0, -4}, 1.5);
  trace_checked(s, "BA", 1e-4);
}

TEST(ContourStability, SmallSphereJustBehindTheRim) {
  // A small sphere just behind the rim of a big mirror, as issue 12 found it (a quarter of the
  // points then lay 1e-3 of the image height off): its reflection is a sliver hugging the limb.
  for (const Vec3 c : {Vec3{1.08, 0, -0.6}, Vec3{0, 1.05, -1.0}, Vec3{0.8, 0.8, -0.9}}) {
    SCOPED_TRACE(testing::Message() << c.x << " " << c.y << " " << c.z);
    const Scene scene = pair_scene({0, 0, 0}, 1, c, 0.12);
    const ContourResult r = trace_checked(scene, "BA", 1e-4);
    ASSERT_GE(r.contours.size(), 1u);
    // It does hug the limb: every point lies within a few percent of A's outline, a circle
    // about the image of A's centre (on the axis) of radius tan(asin(R / D)).
    const Camera cam(scene);
    const double D = length(cam.eye()), rim = std::tan(std::asin(1.0 / D));
    double lo = HUGE_VAL, hi = 0;
    for (const TracedContour& tc : r.contours)
      for (const Vec2& p : tc.component.points) lo = std::min(lo, length(p) / rim), hi = std::max(hi, length(p) / rim);
    std::printf("points between %.4f and %.4f of A's outline radius\n", lo, hi);
    EXPECT_GT(lo, 0.9);
    EXPECT_LT(hi, 1.0 + 1e-9);
  }
}

TEST(ContourStability, ScaleInvariance) {
  const Scene base = load_scene_file(test::source_path("samples/two-spheres.json")).scene;
  const ContourResult r0 = trace_checked(base, "BA", 1e-4);
  const double H = 2 * Camera(base).half_height();
  for (double k : {1e-6, 1e6}) {
    SCOPED_TRACE(k);
    const ContourResult r = trace_checked(scaled_scene(base, k), "BA", 1e-4);
    ASSERT_EQ(r.contours.size(), r0.contours.size());
    // Same picture: every scaled point within 1e-9 of the image height of the unscaled outline
    // (measured with the unscaled scene's oracle).
    const std::vector<int> str = parse_reflection_string(base, "BA");
    const test::Tracer oracle = test::oracle_for(base);
    const auto& P = r.contours[0].component.points;
    for (size_t i = 0; i < P.size(); ++i) {
      const Vec2 d = P[(i + 1) % P.size()] - P[(i + P.size() - 1) % P.size()];
      const double off =
          test::nearest_crossing(oracle, str, P[i], normalize(Vec2(d.y, -d.x)), H, 1e-4 * H);
      ASSERT_FALSE(std::isnan(off));
      EXPECT_LT(std::abs(off) / H, 1e-9);
    }
  }
}

TEST(ContourStability, FarEyeAndOrthographic) {
  Scene far = load_scene_file(test::source_path("samples/two-spheres.json")).scene;
  far.camera.eye = {0, 0, 1e4};
  far.camera.fov_deg = 40.0 * 10 / 1e4;
  EXPECT_EQ(trace_checked(far, "BA", 1e-4).contours.size(), 1u);
  const Scene ortho = load_scene_file(test::source_path("samples/orthographic.json")).scene;
  EXPECT_EQ(trace_checked(ortho, ortho.spheres[1].name + "." + ortho.spheres[0].name, 1e-4)
                .contours.size(),
            1u);
}

TEST(ContourStability, EyeNearASphere) {
  Scene s = pair_scene({0, 0, 0}, 1, {0.8, 0, 1.6}, 0.3);
  s.camera.eye = {0, 0, 1.001};
  s.camera.look_at = {0, 0, 0};
  s.camera.fov_deg = 120;
  EXPECT_EQ(trace_checked(s, "BA", 1e-4).contours.size(), 1u);
}

TEST(ContourStability, LevelEight) {
  const Scene s = pair_scene({-1.05, 0, 0}, 1, {1.05, 0, 0}, 1);
  EXPECT_EQ(trace_checked(s, "ABABABABA", 1e-4, 1e-3).contours.size(), 1u);
}

}  // namespace
}  // namespace catoptric
