// Randomized completeness suite: 1000+ scenes of 2-4 disjoint spheres with strings of levels
// 1-3; every connected group of grid samples inside the region (independent oracle) must lie
// in a traced component unless the oracle measures that component smaller than eps across.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "contour/contour_trace.hpp"
#include "contour_oracle.hpp"

namespace catoptric {
namespace {

// Diameter estimate of the oracle's component around p: twice the farthest outline crossing
// over 16 directions (each found by marching out then bisecting).
double oracle_extent(const Scene& scene, const Camera& cam, const std::vector<int>& str, Vec2 p,
                     double limit) {
  double far = 0;
  for (int k = 0; k < 16; ++k) {
    const Vec2 d(std::cos(k * M_PI / 8), std::sin(k * M_PI / 8));
    double r = limit * 1e-4;
    while (r < limit && test::forced_inside(scene, cam, str, p + r * d)) r *= 2;
    far = std::max(far, r);
  }
  return 2 * far;  // upper bound within a factor 2
}

bool near_traced_outline(const ContourResult& r, Vec2 p) {
  for (const TracedContour& c : r.contours) {
    const auto& P = c.component.points;
    for (size_t i = 0; i < P.size(); ++i) {
      const Vec2 a = P[i], ab = P[(i + 1) % P.size()] - a;
      const double l2 = dot(ab, ab);
      const double u = l2 > 0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
      if (length(a + u * ab - p) <= 0.1 / 8 * std::sqrt(l2)) return true;
    }
  }
  return false;
}

TEST(ContourRandom, NoComponentLargerThanEpsIsMissed) {
  std::mt19937_64 rng(20261214);
  int configs = 0, nonempty = 0, groups_total = 0, missed = 0, tiny_missed = 0;
  int by_level[4] = {0, 0, 0, 0};
  while (configs < 1000) {
    const int count = 2 + int(rng() % 3);
    const Scene scene = test::random_scene(rng, count);
    const Camera cam(scene);
    const double H = 2 * cam.half_height();
    const int level = 1 + int(rng() % 3);
    std::vector<int> str;
    while (int(str.size()) < level + 1) {
      const int s = int(rng() % count);
      if (str.empty() || str.back() != s) str.push_back(s);
    }
    ++configs;
    ++by_level[level];
    const ReflectionField field(scene, str);
    ContourOptions opt;
    opt.eps = 1e-3 * H;
    opt.fit_beziers = false;  // finding is under test; fitting has its own tests
    const ContourResult r = trace_contours(field, opt);
    const Box2 w = field.window();
    const auto groups = test::inside_groups(scene, cam, str, w.lo, w.hi, 40);
    if (!groups.empty()) ++nonempty;
    groups_total += int(groups.size());
    for (const auto& g : groups) {
      bool found = false;
      for (const Vec2& p : g) {
        int parity = 0;
        for (const TracedContour& c : r.contours) parity ^= test::in_polygon(c.component.points, p);
        // A cell centre between a chord of the traced polygon and the true outline (within the
        // chord's sagitta, <= length * max_turn / 8) belongs to that component too.
        if (parity || near_traced_outline(r, p)) {
          found = true;
          break;
        }
      }
      if (found) continue;
      const double extent = oracle_extent(scene, cam, str, g[0], 2 * H);
      if (extent > opt.eps) {
        ++missed;
        ADD_FAILURE() << "config " << configs << " level " << level << ": component near ("
                      << g[0].x << ", " << g[0].y << ") of extent " << extent / H
                      << " image heights missed; diagnostics: "
                      << (r.diagnostics.empty() ? "none" : r.diagnostics[0]);
      } else {
        ++tiny_missed;
      }
    }
  }
  std::printf(
      "configs %d (levels 1/2/3: %d/%d/%d), nonempty %d, oracle groups %d, missed %d, "
      "missed below eps %d\n",
      configs, by_level[1], by_level[2], by_level[3], nonempty, groups_total, missed, tiny_missed);
  EXPECT_EQ(missed, 0);
  EXPECT_GT(nonempty, 300);  // the suite is not vacuous
}

}  // namespace
}  // namespace catoptric
