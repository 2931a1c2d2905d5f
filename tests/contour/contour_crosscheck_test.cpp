// Level 1 two ways: the general tracer against the rotating-plane method of thesis 4.3.2
// (src/reflect/level1.hpp, written independently). Every traced point (exact to round-off)
// must lie within eps of the other method's fitted chain, and the component counts agree. So
// that the check cannot pass on two empty answers, the independent oracle (contour_oracle.hpp)
// says where the reflection exists: there both must have found it.
#include <gtest/gtest.h>

#include "contour/contour_oracle.hpp"
#include "contour/contour_trace.hpp"
#include "reflect/level1.hpp"
#include "scene/scene_load.hpp"
#include "test_support.hpp"

namespace catoptric {
namespace {

double distance_to_chain(const std::vector<ContourComponent>& comps, Vec2 p) {
  double best = INFINITY;
  for (const ContourComponent& c : comps)
    for (const Cubic& q : c.beziers) {
      Vec2 prev = q.eval(0);
      for (int i = 1; i <= 256; ++i) {  // dense polyline: its sagitta is far below eps
        const Vec2 cur = q.eval(i / 256.0), ab = cur - prev;
        const double l2 = dot(ab, ab);
        const double u = l2 > 0 ? std::clamp(dot(p - prev, ab) / l2, 0.0, 1.0) : 0.0;
        best = std::min(best, length(prev + u * ab - p));
        prev = cur;
      }
    }
  return best;
}

TEST(ContourCrossCheck, TraceAgreesWithRotatingPlanesAtLevel1) {
  int cases = 0, nonempty = 0;
  for (const char* sample :
       {"two-spheres.json", "five-balls.json", "kaleidoscope.json", "orthographic.json"}) {
    const Scene scene = load_scene_file(test::source_path(std::string("samples/") + sample)).scene;
    const test::Tracer oracle = test::oracle_for(scene);
    const double H = 2 * oracle.basis().h;
    const double eps = 1e-4 * H;
    const int m = std::min<int>(3, int(scene.spheres.size()));
    for (int s = 0; s < m; ++s)
      for (int o = 0; o < m; ++o) {
        if (s == o) continue;
        SCOPED_TRACE(std::string(sample) + " " + scene.spheres[s].name + " in " +
                     scene.spheres[o].name);
        const ReflectionField field(scene, {s, o});
        ContourOptions opt;
        opt.eps = eps;
        const ContourResult r = trace_contours(field, opt);
        const auto other = level1_contour_numerical(scene, s, o, eps);
        ASSERT_EQ(r.contours.size(), other.size());
        const Box2 w = field.window();
        const bool exists = !test::inside_groups(oracle, {s, o}, w.lo, w.hi, 48).empty();
        if (exists) {
          EXPECT_FALSE(r.contours.empty()) << "the oracle sees this reflection";
        }
        ++cases;
        nonempty += !r.contours.empty();
        double worst = 0;
        for (const TracedContour& c : r.contours)
          for (const Vec2& p : c.component.points)
            worst = std::max(worst, distance_to_chain(other, p));
        EXPECT_LE(worst, 1.01 * eps) << "worst " << worst / H << " of the image height";
      }
  }
  std::printf("%d cases, %d with contours\n", cases, nonempty);
  EXPECT_GE(nonempty, cases / 2);  // not vacuous: most of these pairs do see each other
}

}  // namespace
}  // namespace catoptric
