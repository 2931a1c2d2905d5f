// Independent oracle for the contour tests: the forced ray chain of the independent tracer
// (tests/oracle/oracle_trace.hpp: its own camera, intersection and reflection, written from the
// spec), with no use of src/contour, src/scene's camera or the geometry core. Membership,
// boundary location by bisection, connected pixel groups on a grid.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "core/vec.hpp"
#include "oracle/oracle_trace.hpp"
#include "scene/scene.hpp"

namespace catoptric::test {

using oracle::Tracer;

// The oracle for an engine scene built in code (a plain copy of its fields).
inline Tracer oracle_for(const Scene& scene) {
  return Tracer(oracle::from_engine(scene));
}

// Eye ray through (x, y) forced to hit string[n], .., string[0] (string order, S0 first).
inline bool forced_inside(const Tracer& oracle, const std::vector<int>& str, Vec2 p) {
  return oracle.forced_chain(str, p.x, p.y);
}

// Signed distance along unit direction n from p to the region's outline, found by bisection
// on [-reach, reach]; NaN when membership does not change over that interval.
inline double boundary_offset(const Tracer& oracle, const std::vector<int>& str, Vec2 p, Vec2 n,
                              double reach) {
  double lo = -reach, hi = reach;
  const bool in_lo = forced_inside(oracle, str, p + lo * n);
  if (in_lo == forced_inside(oracle, str, p + hi * n)) return NAN;
  for (int i = 0; i < 200 && hi - lo > 1e-17 * (1 + std::abs(lo)); ++i) {
    const double mid = 0.5 * (lo + hi);
    if (forced_inside(oracle, str, p + mid * n) == in_lo)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

// Signed offset along unit n from p to the NEAREST outline crossing on that line (either
// side), up to max_reach: geometric search from 1e-13 * scale outwards on both sides, then
// bisection. Unlike a symmetric bracket this also works across slivers thinner than the
// offset. NaN when membership does not change within max_reach.
// A geometric search skips slivers narrower than the current step, so with fine_step > 0 the
// first 4000 steps are linear (fine_step apart): slivers down to that width are seen.
inline double nearest_crossing(const Tracer& oracle, const std::vector<int>& str, Vec2 p, Vec2 n,
                               double scale, double max_reach, double fine_step = 0) {
  const bool m0 = forced_inside(oracle, str, p);
  double prev = 0;
  int linear = fine_step > 0 ? 4000 : 0;
  auto next = [&](double s) { return linear-- > 0 ? s + fine_step : s * 2; };
  for (double s = fine_step > 0 ? std::min(fine_step, 1e-13 * scale) : 1e-13 * scale;
       s <= max_reach; prev = s, s = next(s)) {
    for (double sign : {1.0, -1.0}) {
      if (forced_inside(oracle, str, p + sign * s * n) == m0) continue;
      double lo = prev, hi = s;  // m0 at lo, not m0 at hi
      for (int i = 0; i < 200 && hi - lo > 1e-17 * (1 + hi); ++i) {
        const double mid = 0.5 * (lo + hi);
        (forced_inside(oracle, str, p + sign * mid * n) == m0 ? lo : hi) = mid;
      }
      return sign * 0.5 * (lo + hi);
    }
  }
  return NAN;
}

// Even-odd point-in-polygon.
inline bool in_polygon(const std::vector<Vec2>& poly, Vec2 p) {
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    if ((poly[i].y > p.y) != (poly[j].y > p.y) &&
        p.x < (poly[j].x - poly[i].x) * (p.y - poly[i].y) / (poly[j].y - poly[i].y) + poly[i].x)
      in = !in;
  return in;
}

// Connected groups (4-neighbour) of grid cells whose centre is inside; each group as the
// list of its cell centres.
inline std::vector<std::vector<Vec2>> inside_groups(const Tracer& oracle,
                                                    const std::vector<int>& str, Vec2 lo, Vec2 hi,
                                                    int n) {
  std::vector<int> label(size_t(n) * n, -2);
  auto centre = [&](int i, int j) {
    return Vec2(lo.x + (i + 0.5) * (hi.x - lo.x) / n, lo.y + (j + 0.5) * (hi.y - lo.y) / n);
  };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      label[size_t(j) * n + i] = forced_inside(oracle, str, centre(i, j)) ? -1 : -2;
  std::vector<std::vector<Vec2>> groups;
  std::vector<std::pair<int, int>> stack;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (label[size_t(j) * n + i] != -1) continue;
      const int g = int(groups.size());
      groups.emplace_back();
      stack.push_back({i, j});
      label[size_t(j) * n + i] = g;
      while (!stack.empty()) {
        auto [a, b] = stack.back();
        stack.pop_back();
        groups[g].push_back(centre(a, b));
        const int da[4] = {1, -1, 0, 0}, db[4] = {0, 0, 1, -1};
        for (int k = 0; k < 4; ++k) {
          const int x = a + da[k], y = b + db[k];
          if (x < 0 || y < 0 || x >= n || y >= n || label[size_t(y) * n + x] != -1) continue;
          label[size_t(y) * n + x] = g;
          stack.push_back({x, y});
        }
      }
    }
  return groups;
}

// A scene of `count` disjoint spheres seen from (0, 0, 10), for randomized suites.
inline Scene random_scene(std::mt19937_64& rng, int count) {
  std::uniform_real_distribution<double> pos(-2.2, 2.2), rad(0.25, 1.2);
  Scene s;
  s.width = 640;
  s.height = 480;
  s.max_depth = 4;
  while (int(s.spheres.size()) < count) {
    Sphere sp;
    sp.center = {pos(rng), pos(rng), pos(rng)};
    sp.radius = rad(rng);
    bool ok = true;
    for (const Sphere& o : s.spheres)
      ok = ok && length(o.center - sp.center) > o.radius + sp.radius + 0.02;
    if (!ok) continue;
    sp.name = std::string(1, char('A' + s.spheres.size()));
    sp.reflectance = 0.5;
    sp.color = {0.5, 0.5, 0.5};
    s.spheres.push_back(sp);
  }
  return s;
}

}  // namespace catoptric::test
