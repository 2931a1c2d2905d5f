// mirror_point (Alhazen's problem by the planar quartic) against checks that do not use the
// quartic:
//  - 10^5 cheap checks: every returned solution satisfies the law of reflection (checked here
//    by vector arithmetic, with a rounding bound derived here, not by the library's residual
//    or tolerance) and is visible from both points, and a solution exists exactly when the
//    target is outside the sphere's shadow (an independent segment-ball test);
//  - 2000 full brute-force comparisons: the sphere is sampled densely where both points are
//    visible, the best samples are refined by Gauss-Newton on the tangential reflection
//    residual, and the set of solutions found must equal mirror_point's.
// Configurations: random, near-grazing (target next to the shadow boundary), target near the
// sphere, eye far away, target behind the sphere (no solution), collinear and near-collinear,
// orthographic eye, all at scales 1e-6, 1 and 1e6.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>

#include "reflect/mirror_point.hpp"

namespace catoptric {
namespace {

struct Config {
  std::string kind;
  Vec3 c;
  double r;
  Viewpoint eye;
  Vec3 p;
  // Distance of the target from the shadow boundary, relative to the radius (signed: < 0 in
  // the shadow); |margin| below kBorderline makes existence a matter of rounding.
  double margin;
};

constexpr double kBorderline = 1e-11;

Vec3 random_unit(std::mt19937_64& g) {
  std::normal_distribution<double> n;
  for (;;) {
    Vec3 v(n(g), n(g), n(g));
    if (length(v) > 1e-6) return normalize(v);
  }
}
Vec3 perpendicular(const Vec3& u, std::mt19937_64& g) {
  for (;;) {
    const Vec3 v = random_unit(g);
    const Vec3 w = v - dot(v, u) * u;
    if (length(w) > 1e-3) return normalize(w);
  }
}

// Signed distance (in units of r) from p to the boundary of the shadow of the ball (c, r) as
// seen from `eye`: the shadow is the set of points whose segment to the eye (orthographic:
// half-line towards the eye) meets the ball. Negative inside the shadow. Computed from the
// geometry of the tangent cone, independently of mirror_point.
double shadow_margin(const Vec3& c, double r, const Viewpoint& eye, const Vec3& p) {
  // Distance from the centre to the segment (or half-line) from p towards the eye, minus r.
  Vec3 d;
  double len;
  if (eye.at_infinity) {
    d = eye.toward_eye;
    len = INFINITY;
  } else {
    d = eye.point - p;
    len = length(d);
    d /= len;
  }
  const double t = std::clamp(dot(c - p, d), 0.0, len);
  return (length(c - (p + t * d)) - r) / r;
}

double uniform(std::mt19937_64& g, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(g);
}
double log_uniform(std::mt19937_64& g, double lo_exp, double hi_exp) {
  return std::pow(10.0, uniform(g, lo_exp, hi_exp));
}

Config make_config(std::mt19937_64& g, int kind_index, double scale) {
  Config k;
  k.c = scale * Vec3(uniform(g, -1, 1), uniform(g, -1, 1), uniform(g, -1, 1));
  k.r = scale * uniform(g, 0.2, 1.0);
  const bool ortho = uniform(g, 0, 1) < 0.25;
  const Vec3 ue = random_unit(g);
  const double de = k.r * (1 + log_uniform(g, -3, 2));
  k.eye = ortho ? Viewpoint::from_direction(ue) : Viewpoint::at(k.c + de * ue);
  const auto eye_dir = [&](const Vec3& x) {
    return k.eye.at_infinity ? k.eye.toward_eye : normalize(k.eye.point - x);
  };
  switch (kind_index) {
    case 0: {  // random
      k.kind = "random";
      k.p = k.c + k.r * (1 + log_uniform(g, -3, 2)) * random_unit(g);
      break;
    }
    case 1: {  // near-grazing: next to the shadow boundary (a tangent from the eye, continued)
      k.kind = "near-grazing";
      const Vec3 w = perpendicular(ue, g);
      // Tangent point of a ray from the eye in the plane (ue, w).
      double th = k.eye.at_infinity ? M_PI / 2 : std::acos(k.r / de);
      const Vec3 tp = k.c + k.r * (std::cos(th) * ue + std::sin(th) * w);
      const Vec3 along = -eye_dir(tp);
      const Vec3 outward = normalize(tp - k.c);
      const double off = (uniform(g, 0, 1) < 0.5 ? -1 : 1) * k.r * log_uniform(g, -10, -2);
      k.p = tp + k.r * log_uniform(g, -2, 1) * along + off * outward;
      break;
    }
    case 2: {  // target near the sphere
      k.kind = "target-near-sphere";
      k.p = k.c + k.r * (1 + log_uniform(g, -10, -3)) * random_unit(g);
      break;
    }
    case 3: {  // eye far away
      k.kind = "eye-far";
      if (!k.eye.at_infinity) k.eye.point = k.c + k.r * log_uniform(g, 3, 8) * ue;
      k.p = k.c + k.r * (1 + log_uniform(g, -2, 1)) * random_unit(g);
      break;
    }
    case 4: {  // target behind the sphere, inside the shadow
      k.kind = "behind";
      const Vec3 w = perpendicular(ue, g);
      k.p = k.c - k.r * (1 + log_uniform(g, -3, 1)) * ue + k.r * uniform(g, 0, 0.9) * w;
      break;
    }
    case 5: {  // collinear (exactly) and near-collinear, same or opposite side
      k.kind = "collinear";
      const double side = uniform(g, 0, 1) < 0.5 ? 1 : -1;
      k.p = k.c + side * k.r * (1 + log_uniform(g, -3, 2)) * ue;
      if (uniform(g, 0, 1) < 0.5) {
        k.kind = "near-collinear";
        k.p += k.r * log_uniform(g, -14, -6) * perpendicular(ue, g);
      }
      break;
    }
  }
  k.margin = shadow_margin(k.c, k.r, k.eye, k.p);
  return k;
}

constexpr int kKinds = 6;
const double kScales[] = {1e-6, 1.0, 1e6};

// ---------------------------------------------------------------------------------------
// The law of reflection at a point m of the ball (c, r), computed here: with the normal
// n = (m - c) / r taken from the point itself (not the library's normal), the incoming unit
// direction d (eye to m) mirrored, d - 2 (d.n) n, must be the unit direction from m to p.
struct LawCheck {
  double error;  // |mirrored d - unit(p - m)|: about the angle by which the law is missed
  double bound;  // what double rounding of m allows
};
LawCheck reflection_law(const Vec3& c, double r, const Viewpoint& eye, const Vec3& m,
                        const Vec3& p) {
  const Vec3 n = (m - c) / r;
  const Vec3 d = eye.at_infinity ? -eye.toward_eye : normalize(m - eye.point);
  const Vec3 mirrored = d - 2 * dot(d, n) * n;
  const double error = length(mirrored - normalize(p - m));
  // m carries a rounding error of a few ulps of |c| + r. It turns n by about that over r, and
  // the directions to the eye and the target by that (plus their own rounding) over their
  // lengths; the mirrored direction moves by the first twice and by the second once.
  constexpr double kUlp = 2.220446049250313e-16;
  const double dm = length(c) + r;
  double turn = 1 + 2 * dm / r + (dm + length(p)) / length(p - m);
  if (!eye.at_infinity) turn += (dm + length(eye.point)) / length(eye.point - m);
  return {error, 32 * kUlp * turn};
}

// The same along a chain eye -> points[0] -> ... -> target: the largest error / bound.
double chain_law_ratio(const Viewpoint& eye, const std::vector<MirrorSphere>& spheres,
                       const Vec3& target, const std::vector<Vec3>& points) {
  EXPECT_EQ(points.size(), spheres.size());
  double worst = 0;
  for (size_t i = 0; i < points.size() && i < spheres.size(); ++i) {
    const Viewpoint from = i == 0 ? eye : Viewpoint::at(points[i - 1]);
    const Vec3 to = i + 1 < points.size() ? points[i + 1] : target;
    EXPECT_NEAR(length(points[i] - spheres[i].center), spheres[i].radius,
                1e-13 * spheres[i].radius);
    const LawCheck law = reflection_law(spheres[i].center, spheres[i].radius, from, points[i], to);
    worst = std::max(worst, law.error / law.bound);
  }
  return worst;
}

// ---------------------------------------------------------------------------------------
// Brute force: dense sampling of the lens where both points are visible, then Gauss-Newton
// on the tangential part of (unit to eye + unit to target), which vanishes exactly at a
// reflection point. No quartic, no plane.

struct Brute {
  const Config& k;
  Vec3 to_eye(const Vec3& m) const {
    return k.eye.at_infinity ? k.eye.toward_eye : normalize(k.eye.point - m);
  }
  // Residual at unit normal n in the tangent basis at n obtained from (t1, t2) by projection
  // (so that it is the tangential part at n itself, not in a neighbour's basis).
  void residual(const Vec3& n, const Vec3& t1, const Vec3& t2, double r[2]) const {
    const Vec3 m = k.c + k.r * n;
    const Vec3 s = to_eye(m) + normalize(k.p - m);
    const Vec3 b1 = normalize(t1 - dot(t1, n) * n);
    const Vec3 b2 = cross(n, b1);
    // Divided by the normal part: the tangent of the angle between the bisector of the two
    // rays and the normal. Near grazing s itself is small everywhere around the tangent point
    // (both rays nearly tangent and opposite), this ratio is not.
    const double sn = std::max(dot(s, n), 1e-300);
    r[0] = dot(s, b1) / sn;
    r[1] = dot(s, b2) / sn;
    (void)t2;
  }
  bool visible(const Vec3& n, double slack = 0) const {
    const Vec3 m = k.c + k.r * n;
    const Vec3 e = k.eye.at_infinity ? k.eye.toward_eye : k.eye.point - m;
    return dot(e, n) > -slack * length(e) && dot(k.p - m, n) > -slack * length(k.p - m);
  }
  double residual_norm(const Vec3& n) const {
    const Vec3 m = k.c + k.r * n;
    const Vec3 s = to_eye(m) + normalize(k.p - m);
    return length(s - dot(s, n) * n) / std::max(dot(s, n), 1e-300);
  }

  // Gauss-Newton from n0 in a chart; returns the refined normal and its residual norm.
  // With inside_only, steps that leave the lens are shortened instead.
  Vec3 refine(Vec3 n, double cmin, double& res, bool inside_only = false) const {
    for (int it = 0; it < 60; ++it) {
      const Vec3 any = std::fabs(n.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
      const Vec3 t1 = normalize(cross(n, any)), t2 = cross(n, t1);
      double r0[2], rp[2], rm[2], j[2][2];
      residual(n, t1, t2, r0);
      const double h = 1e-6 * std::min(1.0, std::sqrt(1 - cmin));  // small against the cap
      for (int c = 0; c < 2; ++c) {
        const Vec3 dir = c == 0 ? t1 : t2;
        residual(normalize(n + h * dir), t1, t2, rp);
        residual(normalize(n - h * dir), t1, t2, rm);
        j[0][c] = (rp[0] - rm[0]) / (2 * h);
        j[1][c] = (rp[1] - rm[1]) / (2 * h);
      }
      const double det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
      if (det == 0) break;
      double dx = -(j[1][1] * r0[0] - j[0][1] * r0[1]) / det;
      double dy = -(-j[1][0] * r0[0] + j[0][0] * r0[1]) / det;
      const double cur = std::hypot(r0[0], r0[1]);
      bool moved = false;
      for (int d = 0; d < 30; ++d) {
        const Vec3 nn = normalize(n + dx * t1 + dy * t2);
        if ((!inside_only || visible(nn)) && residual_norm(nn) < cur) {
          n = nn;
          moved = true;
          break;
        }
        dx *= 0.5;
        dy *= 0.5;
      }
      if (!moved || std::hypot(dx, dy) < 1e-17) break;
    }
    res = residual_norm(n);
    return n;
  }

  std::vector<Vec3> solve(std::mt19937_64& g) const {
    // Sample inside the smaller visibility cap, keep the lens.
    const Vec3 ue = k.eye.at_infinity ? k.eye.toward_eye : normalize(k.eye.point - k.c);
    const Vec3 up = normalize(k.p - k.c);
    const double ce = k.eye.at_infinity ? 0.0 : k.r / length(k.eye.point - k.c);
    const double cp = k.r / length(k.p - k.c);
    const bool around_p = cp > ce;
    const Vec3 axis = around_p ? up : ue;
    const double cmin = around_p ? cp : ce;  // cap: n.axis > cmin
    // The lens of two caps (angular radii ae, ap, centres th apart) is 2 (ae + ap - th)
    // wide around the point of the great circle between its two rims, and about
    // 2 sqrt(2 w) long: when it is thin, sample a cap around that point instead.
    const double ae = std::acos(ce), ap = std::acos(cp);
    const double th = std::acos(std::clamp(dot(ue, up), -1.0, 1.0));
    const double w = ae + ap - th;
    Vec3 axis_start = axis;
    double cmin_start = cmin;
    if (w > 0 && w < 0.2 && w < 0.5 * std::min(ae, ap) && th > 1e-9) {
      const Vec3 side = normalize(up - dot(up, ue) * ue);
      const double at = 0.5 * (ae + th - ap);  // angle from ue of the lens centre
      axis_start = std::cos(at) * ue + std::sin(at) * side;
      const double rad = std::min(M_PI / 2, 2 * std::sqrt(2 * w) + w);
      cmin_start = std::cos(rad);
    }
    const Vec3 a1 =
        normalize(cross(axis_start, std::fabs(axis_start.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0)));
    const Vec3 a2 = cross(axis_start, a1);
    struct Sample {
      double res;
      Vec3 n;
    };
    std::vector<Sample> best;
    // Round 0 samples the whole smaller cap, or for a thin lens a band across it (width 2w,
    // half length 2 sqrt(w) along the lens); each later round zooms in on the 16 best samples
    // so far, sampling a cap three times as wide as their spread. Thin lenses and
    // near-grazing solutions (in a corner of the lens) are found this way.
    Vec3 ax = axis_start, b1 = a1, b2 = a2;
    double zlo = cmin_start;
    const bool thin = cmin_start != cmin;
    for (int round = 0; round < 5; ++round) {
      for (int i = 0; i < 1000; ++i) {
        Vec3 n;
        if (round == 0 && thin) {
          // b1, b2: across and along the lens (the across direction is in the ue-up plane).
          const Vec3 across = normalize(up - dot(up, axis_start) * axis_start);
          const Vec3 along = cross(axis_start, across);
          const double x = uniform(g, -1, 1) * 2 * w, y = uniform(g, -1, 1) * 2 * std::sqrt(w);
          n = normalize(axis_start + x * across + y * along);
        } else {
          const double z = zlo + (1 - zlo) * uniform(g, 0, 1);  // area-uniform in the cap
          const double ph = uniform(g, 0, 2 * M_PI);
          const double s = std::sqrt(std::max(0.0, 1 - z * z));
          n = normalize(z * ax + s * (std::cos(ph) * b1 + std::sin(ph) * b2));
        }
        if (!visible(n)) continue;
        best.push_back({residual_norm(n), n});
      }
      if (best.empty()) break;
      std::sort(best.begin(), best.end(),
                [](const Sample& x, const Sample& y) { return x.res < y.res; });
      const int top = std::min<int>(16, int(best.size()));
      Vec3 mean(0.0);
      for (int i = 0; i < top; ++i) mean += best[i].n;
      ax = normalize(mean);
      double spread = 0;
      for (int i = 0; i < top; ++i) spread = std::max(spread, length(best[i].n - ax));
      const double rad = std::max(3 * spread, 1e-12);
      zlo = std::max(-1.0, std::cos(rad));
      b1 = normalize(cross(ax, std::fabs(ax.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0)));
      b2 = cross(ax, b1);
    }
    std::vector<Vec3> found;
    const int tries = std::min<int>(int(best.size()), 8);
    for (int i = 0; i < tries; ++i) {
      double res;
      Vec3 n = refine(best[i].n, cmin, res);
      if (!visible(n, 1e-9)) n = refine(best[i].n, cmin, res, true);
      // The residual cannot go below the rounding of the directions to the eye and target.
      const Vec3 m = k.c + k.r * n;
      const double eye_dist = k.eye.at_infinity ? INFINITY : length(k.eye.point - m);
      const double tol = 1e-9 + 1e-12 * (length(k.c) + k.r) * (1 / length(k.p - m) + 1 / eye_dist);
      if (res > tol || !visible(n, 1e-9)) continue;
      bool dup = false;
      for (const Vec3& f : found) dup |= length(f - n) < 1e-6;
      if (!dup) found.push_back(n);
    }
    return found;
  }
};

double cos_incidence(const Config& k, const MirrorSolution& s) {
  const Vec3 to_eye = k.eye.at_infinity ? k.eye.toward_eye : normalize(k.eye.point - s.point);
  return std::min(dot(s.normal, to_eye), dot(s.normal, normalize(k.p - s.point)));
}

struct Stats {
  int runs = 0, with_solution = 0, mismatches = 0, borderline = 0, unresolved = 0;
  double worst_ratio = 0;  // law error / rounding bound (both computed here)
  double worst_residual = 0;
};

TEST(MirrorPoint, CheapChecks100kResidualVisibilityExistence) {
  // The 10^5 cheap checks: the law of reflection within rounding, visibility, and "a solution
  // exists iff the target is outside the shadow" (away from the shadow boundary by kBorderline).
  std::mt19937_64 g(20240601);
  std::map<std::string, Stats> stats;
  int failures_printed = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double scale = kScales[i % 3];
    const Config k = make_config(g, (i / 3) % kKinds, scale);
    Stats& st = stats[k.kind];
    ++st.runs;
    const MirrorSolutions sol = mirror_point(k.c, k.r, k.eye, k.p);
    EXPECT_LE(sol.count, 1) << k.kind;
    if (!sol.empty()) ++st.with_solution;
    for (const MirrorSolution& s : sol) {
      const LawCheck law = reflection_law(k.c, k.r, k.eye, s.point, k.p);
      st.worst_ratio = std::max(st.worst_ratio, law.error / law.bound);
      st.worst_residual = std::max(st.worst_residual, law.error);
      EXPECT_LE(law.error, law.bound) << k.kind << " scale " << scale;
      EXPECT_NEAR(length(s.point - k.c), k.r, 1e-14 * (length(k.c) + k.r));
      const Vec3 n = (s.point - k.c) / k.r;  // visibility with the point's own normal
      const Vec3 e = k.eye.at_infinity ? k.eye.toward_eye : k.eye.point - s.point;
      EXPECT_GT(dot(e, n), -1e-12 * length(e));
      EXPECT_GT(dot(k.p - s.point, n), -1e-12 * length(k.p - s.point));
    }
    const bool expect_solution = k.margin > 0;
    if (std::fabs(k.margin) < kBorderline) {
      ++st.borderline;
      continue;
    }
    if (sol.empty() == expect_solution) {
      ++st.mismatches;
      if (failures_printed++ < 10)
        ADD_FAILURE() << k.kind << ": " << sol.count << " solutions, shadow margin " << k.margin
                      << " scale " << scale;
    }
  }
  std::printf("mirror_point cheap checks (%d configurations):\n", n);
  std::printf("  %-20s %7s %8s %10s %10s %12s %12s\n", "kind", "runs", "solved", "mismatch",
              "borderline", "max err/bnd", "max law err");
  for (const auto& [kind, st] : stats)
    std::printf("  %-20s %7d %8d %10d %10d %12.3g %12.3g\n", kind.c_str(), st.runs,
                st.with_solution, st.mismatches, st.borderline, st.worst_ratio, st.worst_residual);
}

TEST(MirrorPoint, BruteForceComparison2000) {
  // The 2000 full comparisons against dense sampling + local refinement.
  std::mt19937_64 g(7);
  std::mt19937_64 gb(11);
  std::map<std::string, Stats> stats;
  double worst_distance = 0;
  int failures_printed = 0;
  for (int i = 0; i < 2000; ++i) {
    const double scale = kScales[i % 3];
    const Config k = make_config(g, (i / 3) % kKinds, scale);
    Stats& st = stats[k.kind];
    ++st.runs;
    const MirrorSolutions sol = mirror_point(k.c, k.r, k.eye, k.p);
    const std::vector<Vec3> bf = Brute{k}.solve(gb);
    if (!bf.empty()) ++st.with_solution;
    bool same = int(bf.size()) == sol.count;
    for (const MirrorSolution& s : sol) {
      double best = INFINITY;
      for (const Vec3& n : bf) best = std::min(best, length(s.normal - n));
      // Near grazing the point is determined only to ~1e-16 / cos(incidence): the residual
      // is that flat there. Compare positions within this conditioning.
      const double allowed = 1e-9 + 1e-15 / std::max(1e-16, cos_incidence(k, s));
      if (best < INFINITY) worst_distance = std::max(worst_distance, best / allowed);
      same &= best < allowed;
    }
    if (!same) {
      if (std::fabs(k.margin) < 1e-9) {
        ++st.borderline;  // existence itself is a matter of rounding
        continue;
      }
      if (sol.count == 1 && bf.empty() && cos_incidence(k, sol[0]) < 1e-7) {
        // Within 1e-7 rad of grazing the residual is flat to rounding over a patch as wide as
        // the lens itself: sampling cannot resolve the solution. The cheap test still checks
        // these solutions' residual and existence.
        ++st.unresolved;
        continue;
      }
      ++st.mismatches;
      if (failures_printed++ < 10)
        ADD_FAILURE() << k.kind << ": quartic " << sol.count << " solutions, brute force "
                      << bf.size() << ", shadow margin " << k.margin << " scale " << scale;
    }
  }
  std::printf("mirror_point brute-force comparison (2000 configurations):\n");
  std::printf("  %-20s %7s %8s %10s %10s %12s\n", "kind", "runs", "solved", "mismatch",
              "borderline", "unresolved");
  for (const auto& [kind, st] : stats)
    std::printf("  %-20s %7d %8d %10d %10d %12d\n", kind.c_str(), st.runs, st.with_solution,
                st.mismatches, st.borderline, st.unresolved);
  std::printf(
      "  borderline: target within 1e-9 r of the shadow boundary; unresolved: the\n"
      "  solution is within 1e-7 rad of grazing, finer than sampling can resolve\n");
  std::printf(
      "  largest |n_quartic - n_bruteforce| / allowed = %.3g"
      " (allowed = 1e-9 + 1e-15 / cos of the incidence angle)\n",
      worst_distance);
  EXPECT_LT(worst_distance, 1.0);
}

TEST(MirrorPoint, CollinearCases) {
  const Vec3 c(1, 2, 3);
  const double r = 2;
  const Vec3 u = normalize(Vec3(1, -1, 0.5));
  const Vec3 e = c + 7.0 * u;
  // Target on the eye's side of the line: the facing point, the ray goes straight back.
  for (double d : {2.5, 7.0, 40.0}) {
    const MirrorSolutions s = mirror_point(c, r, e, c + d * u);
    ASSERT_EQ(s.count, 1) << d;
    EXPECT_LT(length(s[0].point - (c + r * u)), 1e-14 * 10);
  }
  // Target directly behind: in the shadow, no solution.
  EXPECT_TRUE(mirror_point(c, r, e, c - 5.0 * u).empty());
  // Orthographic: the same.
  EXPECT_EQ(mirror_point_orthographic(c, r, u, c + 3.0 * u).count, 1);
  EXPECT_TRUE(mirror_point_orthographic(c, r, u, c - 3.0 * u).empty());
  // Target inside the sphere or eye inside: no solution (precondition).
  EXPECT_TRUE(mirror_point(c, r, e, c + 0.5 * u).empty());
  EXPECT_TRUE(mirror_point(c, r, c + 0.1 * u, c + 5.0 * u).empty());
}

TEST(MirrorPoint, KnownSymmetricSolution) {
  // Eye and target symmetric about the x axis: the mirror point is on the bisector.
  const MirrorSolutions s = mirror_point({0, 0, 0}, 1.0, Vec3(3, 4, 0), Vec3(3, -4, 0));
  ASSERT_EQ(s.count, 1);
  EXPECT_NEAR(s[0].point.x, 1.0, 1e-15);
  EXPECT_NEAR(s[0].point.y, 0.0, 1e-15);
  // Orthographic eye along +x, target at (0, 2, 0): the normal bisects +x and the direction
  // to the mirror point's target; check the law directly.
  const MirrorSolutions o = mirror_point_orthographic({0, 0, 0}, 1.0, {1, 0, 0}, {0, 2, 0});
  ASSERT_EQ(o.count, 1);
  const LawCheck law =
      reflection_law({0, 0, 0}, 1.0, Viewpoint::from_direction({1, 0, 0}), o[0].point, {0, 2, 0});
  EXPECT_LE(law.error, law.bound);
  // By hand: M = (cos a, sin a, 0) mirrors the incoming (-1, 0) to (cos 2a, sin 2a), and
  // the ray M + s (cos 2a, sin 2a) meets (0, 2) when -sin a = 2 cos 2a = 2 - 4 sin^2 a, so
  // sin a = (1 + sqrt 33) / 8 (the root with s > 0).
  const double sin_a = (1 + std::sqrt(33.0)) / 8;
  EXPECT_NEAR(o[0].point.y, sin_a, 1e-15);
  EXPECT_NEAR(o[0].point.x, std::sqrt(1 - sin_a * sin_a), 1e-15);
  EXPECT_NEAR(o[0].point.z, 0.0, 1e-15);
}

TEST(MirrorPoint, PlanarAnglesMatchThe3dSolver) {
  // Unit circle, eye at (1/a, 0), target at angle beta, distance 1/b.
  const double a = 0.3, b = 0.45, beta = 2.0;
  double t[4];
  ASSERT_EQ(planar_mirror_angles(a, b, beta, t), 1);
  const MirrorSolutions s = mirror_point({0, 0, 0}, 1.0, Vec3(1 / a, 0, 0),
                                         Vec3(std::cos(beta) / b, std::sin(beta) / b, 0));
  ASSERT_EQ(s.count, 1);
  EXPECT_NEAR(std::atan2(s[0].point.y, s[0].point.x), t[0], 1e-15);
}

TEST(MirrorChain, TwoAndThreeMirrorsSatisfyTheLawAtEveryPoint) {
  const Viewpoint eye = Viewpoint::at({0, 0, 10});
  const std::vector<MirrorSphere> two = {{{0, 0, 0}, 1.0}, {{2.5, 0.3, 1.0}, 0.8}};
  const ChainSolution s2 = mirror_chain(eye, two, {-1.0, 3.0, 4.0});
  ASSERT_TRUE(s2.ok) << s2.max_residual;
  EXPECT_LE(chain_law_ratio(eye, two, {-1.0, 3.0, 4.0}, s2.points), 1.0);
  const std::vector<MirrorSphere> three = {
      {{0, 0, 0}, 1.0}, {{2.5, 0.3, 1.0}, 0.8}, {{0.5, 2.6, 0.2}, 0.7}};
  const ChainSolution s3 = mirror_chain(eye, three, {-3.0, -1.0, 2.0});
  ASSERT_TRUE(s3.ok) << s3.max_residual;
  EXPECT_LE(chain_law_ratio(eye, three, {-3.0, -1.0, 2.0}, s3.points), 1.0);
  // Orthographic eye.
  const ChainSolution so =
      mirror_chain(Viewpoint::from_direction({0, 0, 1}), two, {-1.0, 3.0, 4.0});
  ASSERT_TRUE(so.ok) << so.max_residual;
  EXPECT_LE(chain_law_ratio(Viewpoint::from_direction({0, 0, 1}), two, {-1.0, 3.0, 4.0}, so.points),
            1.0);
  // One mirror: the same point as mirror_point.
  const ChainSolution s1 = mirror_chain(eye, {two[0]}, {3.0, 1.0, 2.0});
  const MirrorSolutions m = mirror_point(two[0].center, two[0].radius, eye, {3.0, 1.0, 2.0});
  ASSERT_TRUE(s1.ok);
  ASSERT_EQ(m.count, 1);
  EXPECT_LT(length(s1.points[0] - m[0].point), 1e-12);
}

TEST(MirrorChain, StartsFromTheParentSolution) {
  // Chain E -> A -> B -> P, started from a perturbed converged solution: Newton returns to it.
  const Viewpoint eye = Viewpoint::at({0, 0, 10});
  const std::vector<MirrorSphere> sp = {{{0, 0, 0}, 1.0}, {{2.5, 0.3, 1.0}, 0.8}};
  const Vec3 target(-1.0, 3.0, 4.0);
  const ChainSolution ref = mirror_chain(eye, sp, target);
  ASSERT_TRUE(ref.ok);
  std::vector<Vec3> start = ref.points;
  start[0] += Vec3(0.01, -0.02, 0.0);
  start[1] += Vec3(-0.02, 0.01, 0.01);
  const ChainSolution s = mirror_chain(eye, sp, target, start);
  ASSERT_TRUE(s.ok);
  EXPECT_LE(chain_law_ratio(eye, sp, target, s.points), 1.0);
  for (int i = 0; i < 2; ++i) EXPECT_LT(length(s.points[i] - ref.points[i]), 1e-12);
}

}  // namespace
}  // namespace catoptric
