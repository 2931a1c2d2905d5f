// Randomized completeness suite: 1000+ scenes of 2-4 disjoint spheres with strings of levels
// 1-3; every connected group of grid samples inside the region (independent oracle) must lie
// in a traced component unless the oracle measures that component smaller than eps across;
// and no traced outline may be spurious: points well inside it must be in the traced set (filled
// even-odd) exactly where the oracle puts them in the region (disabled: a known tracer bug,
// below).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "contour/contour_trace.hpp"
#include "contour_oracle.hpp"

namespace catoptric {
namespace {

// Diameter estimate of the oracle's component around p: twice the farthest outline crossing
// over 16 directions (each found by marching out then bisecting).
double oracle_extent(const test::Tracer& oracle, const std::vector<int>& str, Vec2 p,
                     double limit) {
  double far = 0;
  for (int k = 0; k < 16; ++k) {
    const Vec2 d(std::cos(k * M_PI / 8), std::sin(k * M_PI / 8));
    double r = limit * 1e-4;
    while (r < limit && test::forced_inside(oracle, str, p + r * d)) r *= 2;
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

// Points deep inside a closed polyline, for the spurious check: a 24 x 24 grid over its box,
// and for thin outlines the midpoints of inward chords: from every k-th vertex along the inward
// normal to where the ray leaves the polygon.
std::vector<Vec2> probe_points(const std::vector<Vec2>& P) {
  Vec2 lo = P[0], hi = lo;
  double twice_area = 0;
  for (size_t i = 0; i < P.size(); ++i) {
    lo = glm::min(lo, P[i]), hi = glm::max(hi, P[i]);
    const Vec2 a = P[i], b = P[(i + 1) % P.size()];
    twice_area += a.x * b.y - a.y * b.x;
  }
  std::vector<Vec2> out;
  for (int j = 0; j < 24; ++j)
    for (int i = 0; i < 24; ++i)
      out.push_back(lo + Vec2((i + 0.5) / 24, (j + 0.5) / 24) * (hi - lo));
  const size_t n = P.size(), step = std::max<size_t>(1, n / 32);
  for (size_t i = 0; i < n; i += step) {
    const Vec2 d = P[(i + 1) % n] - P[(i + n - 1) % n];
    if (length(d) == 0) continue;
    const Vec2 in = (twice_area > 0 ? 1.0 : -1.0) * normalize(Vec2(-d.y, d.x));
    double exit = INFINITY;  // nearest crossing of the ray P[i] + t in, t > 0, with an edge
    for (size_t k = 0; k < n; ++k) {
      if (k == i || (k + 1) % n == i) continue;
      const Vec2 a = P[k], e = P[(k + 1) % n] - a, w = a - P[i];
      const double den = in.x * e.y - in.y * e.x;
      if (den == 0) continue;
      const double t = (w.x * e.y - w.y * e.x) / den, u = (w.x * in.y - w.y * in.x) / den;
      if (t > 0 && u >= 0 && u <= 1) exit = std::min(exit, t);
    }
    if (exit < INFINITY) out.push_back(P[i] + 0.5 * exit * in);
  }
  return out;
}

// A traced outline is spurious when the oracle disagrees with the traced set at every probe
// point that lies inside the outline and off the band where a chord of the traced polygon may
// stray from the true outline (near_traced_outline): for an outer outline no such point is in
// the region, for a hole none is out of it. Outlines with no such probe are unchecked.
enum class Spurious { kNo, kYes, kUnchecked };
Spurious check_component(const test::Tracer& oracle, const std::vector<int>& str,
                         const ContourResult& r, const TracedContour& c) {
  bool any = false;
  for (const Vec2& p : probe_points(c.component.points)) {
    if (!test::in_polygon(c.component.points, p) || near_traced_outline(r, p)) continue;
    bool traced_inside = false;
    for (const TracedContour& o : r.contours)
      traced_inside ^= test::in_polygon(o.component.points, p);
    any = true;
    if (test::forced_inside(oracle, str, p) == traced_inside) return Spurious::kNo;
  }
  return any ? Spurious::kYes : Spurious::kUnchecked;
}

// The suite: 1000 random configurations traced once; `spurious_check` adds the spurious check
// (ADD_FAILURE for each spurious outline found).
struct SuiteCounts {
  int configs = 0, nonempty = 0, groups = 0, missed = 0, tiny_missed = 0;
  int traced = 0, spurious = 0, unchecked = 0;
  int by_level[4] = {0, 0, 0, 0};
};

void check_spurious(const test::Tracer& oracle, const std::vector<int>& str, const ContourResult& r,
                    double H, const std::string& config, SuiteCounts& n) {
  for (const TracedContour& c : r.contours) {
    ++n.traced;
    const Spurious sp = check_component(oracle, str, r, c);
    n.unchecked += sp == Spurious::kUnchecked;
    if (sp != Spurious::kYes) continue;
    ++n.spurious;
    Vec2 lo = c.component.points[0], hi = lo;
    for (const Vec2& p : c.component.points) lo = glm::min(lo, p), hi = glm::max(hi, p);
    ADD_FAILURE() << config << ": spurious outline of " << c.component.points.size()
                  << " points, box (" << lo.x << ", " << lo.y << ") - (" << hi.x << ", " << hi.y
                  << "), " << (hi - lo).x / H << " x " << (hi - lo).y / H << " image heights";
  }
}

void check_missed(const test::Tracer& oracle, const std::vector<int>& str, const ContourResult& r,
                  const ReflectionField& field, double H, double eps, const std::string& config,
                  SuiteCounts& n) {
  const Box2 w = field.window();
  const auto groups = test::inside_groups(oracle, str, w.lo, w.hi, 40);
  if (!groups.empty()) ++n.nonempty;
  n.groups += int(groups.size());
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
    if (extent > eps) {
      ++n.missed;
      ADD_FAILURE() << config << ": component near (" << g[0].x << ", " << g[0].y << ") of extent "
                    << extent / H << " image heights missed; diagnostics: "
                    << (r.diagnostics.empty() ? "none" : r.diagnostics[0]);
    } else {
      ++n.tiny_missed;
    }
  }
}

SuiteCounts run_suite(bool spurious_check) {
  std::mt19937_64 rng(20261214);
  SuiteCounts n;
  while (n.configs < 1000) {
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
    ++n.configs;
    ++n.by_level[level];
    const ReflectionField field(scene, str);
    ContourOptions opt;
    opt.eps = 1e-3 * H;
    opt.fit_beziers = false;  // finding is under test; fitting has its own tests
    const ContourResult r = trace_contours(field, opt);
    const std::string config =
        "config " + std::to_string(n.configs) + " level " + std::to_string(level);
    check_missed(oracle, str, r, field, H, opt.eps, config, n);
    if (spurious_check) check_spurious(oracle, str, r, H, config, n);
  }
  std::printf(
      "configs %d (levels 1/2/3: %d/%d/%d), nonempty %d, oracle groups %d, missed %d, "
      "missed below eps %d; traced outlines %d, spurious %d, too thin to check %d\n",
      n.configs, n.by_level[1], n.by_level[2], n.by_level[3], n.nonempty, n.groups, n.missed,
      n.tiny_missed, n.traced, n.spurious, n.unchecked);
  return n;
}

TEST(ContourRandom, NoComponentLargerThanEpsIsMissed) {
  const SuiteCounts n = run_suite(false);
  EXPECT_EQ(n.missed, 0);
  EXPECT_GT(n.nonempty, 300);  // the suite is not vacuous
}

// No traced outline is spurious: inside every one, at some probe, the traced set (filled
// even-odd, as Region::from_loops fills it) agrees with the oracle. Until 2026-12-24 this failed
// on 12 of the 1011 outlines the suite traces (configs 186, 194, 341 (2), 374, 460, 572, 608 (2),
// 815, 842 and 970; levels 2 and 3; outlines 3e-4 to 1e-2 image heights across): the tracer
// returned one component's outline twice, from two start points next to a sliver's tip, and
// the pair cancelled. The tracer now drops a loop that its own membership contradicts
// everywhere inside (ContourResult::dropped_loops, contour_trace.cpp). Dropping instead any
// loop most of whose vertices lie on an earlier one fixed only 6 of the 12 and broke config 5,
// where two copies of a wrong tip-to-tip join cancel each other and the full outline is traced
// third: there no loop is contradicted, and nothing is dropped.
TEST(ContourRandom, NoTracedOutlineIsSpurious) {
  const SuiteCounts n = run_suite(true);
  EXPECT_EQ(n.spurious, 0);
  EXPECT_LT(n.unchecked, n.traced / 10);  // the check is not vacuous
}

}  // namespace
}  // namespace catoptric
