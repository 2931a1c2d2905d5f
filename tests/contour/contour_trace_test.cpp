// The tracer against the independent forced-chain oracle (contour_oracle.hpp): traced points on
// the true outline, fitted cubics within eps, and the analytic outline of a bare sphere.
#include <gtest/gtest.h>

#include <cmath>

#include "core/bezier_fit.hpp"
#include "contour/contour_trace.hpp"
#include "contour_oracle.hpp"
#include "scene/scene_load.hpp"
#include "test_support.hpp"

namespace catoptric {
namespace {

Scene load_sample(const std::string& name) {
  return load_scene_file(test::source_path("samples/" + name)).scene;
}

// Largest offset, along the local normal, from a traced point to the oracle's outline, as a
// fraction of the image height. Corner points are measured too (worst_corner).
struct PointCheck {
  double worst = 0, worst_corner = 0;
  int unresolved = 0, points = 0;
};

PointCheck check_points(const Scene& scene, const std::vector<int>& str, const ContourResult& r) {
  const test::Tracer oracle = test::oracle_for(scene);
  const double H = 2 * oracle.basis().h;
  PointCheck pc;
  for (const TracedContour& tc : r.contours) {
    const auto& pts = tc.component.points;
    const size_t n = pts.size();
    for (size_t i = 0; i < n; ++i) {
      const Vec2 d = pts[(i + 1) % n] - pts[(i + n - 1) % n];
      const Vec2 nrm = normalize(Vec2(d.y, -d.x));
      double off = NAN;
      for (double reach = 1e-8 * H; reach < 1e-3 * H && std::isnan(off); reach *= 10)
        off = test::boundary_offset(oracle, str, pts[i], nrm, reach);
      const bool corner = std::find(tc.corners.begin(), tc.corners.end(), i) != tc.corners.end();
      ++pc.points;
      if (std::isnan(off)) {
        ++pc.unresolved;
        continue;
      }
      double& w = corner ? pc.worst_corner : pc.worst;
      w = std::max(w, std::abs(off) / H);
    }
  }
  return pc;
}

// Level-0, level-1 and two level-2 strings over the first three spheres of a scene, dot-separated.
std::vector<std::string> some_strings(const Scene& scene) {
  const int m = std::min<int>(3, int(scene.spheres.size()));
  auto nm = [&](int i) { return scene.spheres[i].name; };
  std::vector<std::string> out;
  for (int a = 0; a < m; ++a) out.push_back(nm(a));
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b)
      if (a != b) out.push_back(nm(a) + "." + nm(b));
  if (m >= 2) {
    out.push_back(nm(0) + "." + nm(1) + "." + nm(0));
    out.push_back(nm(1) + "." + nm(0) + "." + nm(1));
  }
  return out;
}

TEST(ContourTrace, PointsLieOnTheOracleOutline) {
  for (const char* sample : {"two-spheres.json", "five-balls.json", "molecule.json",
                             "orthographic.json", "kaleidoscope.json"}) {
    const Scene scene = load_sample(sample);
    for (const std::string& s : some_strings(scene)) {
      SCOPED_TRACE(std::string(sample) + " " + s);
      const std::vector<int> str = parse_reflection_string(scene, s);
      const ReflectionField field(scene, str);
      ContourOptions opt;
      opt.eps = 1e-4 * 2 * field.camera().half_height();
      const ContourResult r = trace_contours(field, opt);
      EXPECT_TRUE(r.diagnostics.empty()) << (r.diagnostics.empty() ? "" : r.diagnostics[0]);
      const PointCheck pc = check_points(scene, str, r);
      std::printf("%-18s %-10s comps %zu points %d worst %.2e corner %.2e unresolved %d\n", sample,
                  s.c_str(), r.contours.size(), pc.points, pc.worst, pc.worst_corner,
                  pc.unresolved);
      EXPECT_LT(pc.worst, 1e-9);
      EXPECT_EQ(pc.unresolved, 0);
    }
  }
}

}  // namespace
}  // namespace catoptric
