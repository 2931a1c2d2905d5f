// Randomized completeness suite: 1000+ scenes of 2-4 disjoint spheres with strings of levels
// 1-3; every connected group of grid samples inside the region (independent oracle) must lie
// in a traced component unless the oracle measures that component smaller than eps across;
// and no traced component may be spurious: points well inside it must be inside the region by
// the oracle.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "contour/contour_trace.hpp"
#include "contour_oracle.hpp"

namespace catoptric {
namespace {

// Diameter estimate of the oracle's component around p: twice the farthest outline crossing
// over 16 directions (each found by marching out then bisecting).
double oracle_extent(const test::Tracer& oracle, const std::vector<int>& str, Vec2 p, double limit) {
  double far = 0;
  for (int k = 0; k < 16; ++k) {
    const Vec2 d(std::cos(k * M_PI / 8), std::sin(k * M_PI / 8));
    double r = limit * 1e-4;
    while (r < limit && test::forced_inside(oracle, str, p + r * d)) r *= 2;
    far = std::max(far, r);
  }
  return 2 * far;  // upper bound within a factor 2
}

// Distance from p to the nearest traced outline.
double distance_to_traced(const ContourResult& r, Vec2 p) {
  double best = INFINITY;
  for (const TracedContour& c : r.contours) {
    const auto& P = c.component.points;
    for (size_t i = 0; i < P.size(); ++i) {
      const Vec2 a = P[i], ab = P[(i + 1) % P.size()] - a;
      const double l2 = dot(ab, ab);
      const double u = l2 > 0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
      best = std::min(best, length(a + u * ab - p));
    }
  }
  return best;
}

// A traced outline is spurious when the oracle disagrees with the traced set at every point of
// a 24 x 24 grid over its box that lies inside the outline and farther than `margin` from every
// traced outline: for an outer outline no such point is in the region, for a hole none is out
// of it. Outlines with no such point (thinner than the grid and the margin) are unchecked.
enum class Spurious { kNo, kYes, kUnchecked };
Spurious check_component(const test::Tracer& oracle, const std::vector<int>& str,
                         const ContourResult& r, const TracedContour& c, double margin) {
  Vec2 lo = c.component.points[0], hi = lo;
  for (const Vec2& p : c.component.points) lo = glm::min(lo, p), hi = glm::max(hi, p);
  bool any = false;
  for (int j = 0; j < 24; ++j)
    for (int i = 0; i < 24; ++i) {
      const Vec2 p = lo + Vec2((i + 0.5) / 24, (j + 0.5) / 24) * (hi - lo);
      if (!test::in_polygon(c.component.points, p)) continue;
      if (distance_to_traced(r, p) <= margin) continue;
      bool traced_inside = false;
      for (const TracedContour& o : r.contours) traced_inside ^= test::in_polygon(o.component.points, p);
      any = true;
      if (test::forced_inside(oracle, str, p) == traced_inside) return Spurious::kNo;
    }
  return any ? Spurious::kYes : Spurious::kUnchecked;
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
  int traced = 0, spurious = 0, unchecked = 0;
  int by_level[4] = {0, 0, 0, 0};
  while (configs < 1000) {
    const int count = 2 + int(rng() % 3);
    const Scene scene = test::random_scene(rng, count);
    const test::Tracer oracle = test::oracle_for(scene);
    const double H = 2 * oracle.basis().h;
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
    const auto groups = test::inside_groups(oracle, str, w.lo, w.hi, 40);
    if (!groups.empty()) ++nonempty;
    groups_total += int(groups.size());
    for (const TracedContour& c : r.contours) {
      ++traced;
      const Spurious sp = check_component(oracle, str, r, c, 2 * opt.eps);
      unchecked += sp == Spurious::kUnchecked;
      if (sp == Spurious::kYes) {
        ++spurious;
        ADD_FAILURE() << "config " << configs << " level " << level << ": spurious component near ("
                      << c.component.points[0].x << ", " << c.component.points[0].y << ")";
      }
    }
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
      const double extent = oracle_extent(oracle, str, g[0], 2 * H);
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
      "missed below eps %d; traced components %d, spurious %d, too thin to check %d\n",
      configs, by_level[1], by_level[2], by_level[3], nonempty, groups_total, missed, tiny_missed,
      traced, spurious, unchecked);
  EXPECT_EQ(missed, 0);
  EXPECT_EQ(spurious, 0);
  EXPECT_GT(nonempty, 300);  // the suite is not vacuous
  EXPECT_LT(unchecked, traced / 10);  // and the spurious check is not either
}

}  // namespace
}  // namespace catoptric
