// The CTM's polygon Boolean operations (Clipper on a 2^-40 grid) against CGAL's exact ones,
// on random and adversarial polygons; trapezoid decomposition against polygon areas and
// point location.
#include <gtest/gtest.h>

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>

#include <cmath>
#include <random>

#include "region/region.hpp"
#include "methods/ctm/shared_chains.hpp"
#include "forest/forest.hpp"
#include "forest/trapezoids.hpp"

namespace catoptric {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using CgalPolygon = CGAL::Polygon_2<K>;
using CgalSet = CGAL::Polygon_set_2<K>;

// A star-shaped random polygon (simple by construction) around c.
Polygon star(std::mt19937_64& rng, Vec2 c, double r, int n) {
  std::uniform_real_distribution<double> u(0.3, 1.0);
  Polygon p;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::acos(-1.0) * i / n;
    p.push_back(c + r * u(rng) * Vec2(std::cos(a), std::sin(a)));
  }
  return p;
}

// CGAL polygon from the same grid-snapped points the Region sees.
CgalPolygon to_cgal(const Grid& g, const Polygon& p) {
  CgalPolygon out;
  for (const Vec2& v : p) out.push_back(K::Point_2(g.to_plane(g.to_fixed(v.x)), g.to_plane(g.to_fixed(v.y))));
  if (out.orientation() == CGAL::CLOCKWISE) out.reverse_orientation();
  return out;
}

double cgal_area(const CgalSet& s) {
  std::vector<CGAL::Polygon_with_holes_2<K>> pwh;
  s.polygons_with_holes(std::back_inserter(pwh));
  double a = 0;
  for (const auto& p : pwh) {
    a += CGAL::to_double(p.outer_boundary().area());
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) a -= std::fabs(CGAL::to_double(h->area()));
  }
  return a;
}

TEST(Region, BooleanOperationsMatchCgal) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const Grid g(1.0);
  for (int trial = 0; trial < 150; ++trial) {
    const Polygon a = star(rng, {u(rng) * 0.3, u(rng) * 0.3}, 0.5 + 0.3 * u(rng), 5 + trial % 40);
    Polygon b = star(rng, {u(rng) * 0.3, u(rng) * 0.3}, 0.5 + 0.3 * u(rng), 5 + trial % 23);
    if (trial % 10 == 0) b = a;  // identical polygons: the degenerate case
    if (trial % 10 == 1) {       // shared vertices and collinear edges
      b = a;
      for (Vec2& v : b) v = 1.5 * v;
    }
    const Region ra = Region::from_loops(g, {a}), rb = Region::from_loops(g, {b});
    const CgalSet ca(to_cgal(g, a)), cb(to_cgal(g, b));
    CgalSet ci = ca, cd = ca, cu = ca;
    ci.intersection(cb);
    cd.difference(cb);
    cu.join(cb);
    // Clipper rounds new intersection vertices to the grid: a relative 1e-9 of area is ample.
    EXPECT_NEAR(ra.intersect(rb).area(), cgal_area(ci), 1e-9) << trial;
    EXPECT_NEAR(ra.subtract(rb).area(), cgal_area(cd), 1e-9) << trial;
    EXPECT_NEAR(ra.unite(rb).area(), cgal_area(cu), 1e-9) << trial;
  }
}

// Many loops a side, as the CTM's cells have (a mirror with dozens of holes): intersect and
// subtract leave out the loops that miss the other operand's box before Clipper runs, which
// must change nothing. Loops are scattered over a jittered lattice, some with holes, and
// sometimes inside one big loop (so the small ones become holes), filled even-odd; CGAL's
// symmetric difference of the same loops is the same set.
TEST(Region, ManyLoopBooleanOperationsMatchCgal) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(-1, 1);
  const Grid g(1.0);
  auto scatter = [&](int trial, double offset, std::vector<Polygon>& loops, CgalSet& set) {
    if (trial % 3 == 0) loops.push_back({{-1.2 + offset, -1.1}, {0.9, -1.2 + offset}, {1.1, 1.0}, {-1.0, 0.8 + offset}});
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 8; ++j) {
        if (rng() % 3 == 0) continue;
        const Vec2 c{-0.875 + 0.25 * i + offset + 0.03 * u(rng), -0.875 + 0.25 * j + 0.03 * u(rng)};
        loops.push_back(star(rng, c, 0.1, 5 + int(rng() % 12)));
        if (rng() % 2) loops.push_back(star(rng, c, 0.025, 5 + int(rng() % 6)));
      }
    for (const Polygon& l : loops) set.symmetric_difference(CgalSet(to_cgal(g, l)));
  };
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<Polygon> la, lb, lc;
    CgalSet ca, cb, cc;
    scatter(trial, 0.0, la, ca);
    scatter(trial + 1, 0.11 + 0.01 * (trial % 7), lb, cb);
    scatter(trial + 2, -0.3, lc, cc);
    // A third operand far off for subtract_all: every one of its loops misses A's box.
    if (trial % 2) {
      lc.clear(), cc.clear();
      lc.push_back(star(rng, {5, 5}, 0.5, 9));
      cc = CgalSet(to_cgal(g, lc[0]));
    }
    const Region ra = Region::from_loops(g, la), rb = Region::from_loops(g, lb), rc = Region::from_loops(g, lc);
    ASSERT_NEAR(ra.area(), cgal_area(ca), 1e-9) << trial;
    CgalSet ci = ca, cd = ca, cdd = ca;
    ci.intersection(cb);
    cd.difference(cb);
    cdd.difference(cb);
    cdd.difference(cc);
    EXPECT_NEAR(ra.intersect(rb).area(), cgal_area(ci), 1e-9) << trial;
    EXPECT_NEAR(rb.intersect(ra).area(), cgal_area(ci), 1e-9) << trial;
    EXPECT_NEAR(ra.subtract(rb).area(), cgal_area(cd), 1e-9) << trial;
    EXPECT_NEAR(ra.subtract_all({&rb, &rc}).area(), cgal_area(cdd), 1e-9) << trial;
    // A small window onto A, as the limb estimates cut their tiles: most of A's loops miss it.
    const Region w = Region::rectangle(g, -0.3, -0.2, 0.05, 0.1);
    CgalSet cw(to_cgal(g, {{-0.3, -0.2}, {0.05, -0.2}, {0.05, 0.1}, {-0.3, 0.1}}));
    cw.intersection(ca);
    EXPECT_NEAR(w.intersect(ra).area(), cgal_area(cw), 1e-12) << trial;
    EXPECT_NEAR(ra.intersect(w).area(), cgal_area(cw), 1e-12) << trial;
  }
}

// A thick spiral strip round c: one loop of hundreds of vertices that winds round a small box
// near its centre many times, passes beside it, and has vertices on every side of it.
Polygon spiral(Vec2 c, double turns, double r0, double r1, double width, int per_turn) {
  Polygon out, back;
  const int n = int(turns * per_turn);
  for (int i = 0; i <= n; ++i) {
    const double t = double(i) / n, a = 2 * std::acos(-1.0) * turns * t, r = r0 + (r1 - r0) * t;
    const Vec2 d{std::cos(a), std::sin(a)};
    out.push_back(c + r * d);
    back.push_back(c + (r + width) * d);
  }
  out.insert(out.end(), back.rbegin(), back.rend());
  return out;
}

// Intersect, subtract and subtract_all first cut each loop of one operand to the other's box
// (region.cpp, reduced_to: runs of vertices beyond one side of the box become their two ends).
// Against CGAL on long outlines (spirals, combs of many loops) and small operands placed inside,
// across, on the lines of and beside their boxes, and on lattice points that put vertices
// exactly on the box's sides: the area, and the side of points sampled round the small operand.
TEST(Region, SmallOperandsAgainstLongOutlinesMatchCgal) {
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> u(-1, 1);
  const Grid g(1.0);
  for (int trial = 0; trial < 120; ++trial) {
    std::vector<Polygon> big;
    if (trial % 3 == 0) {
      big.push_back(spiral({0, 0}, 2 + trial % 5, 0.05, 0.9, 0.04 + 0.01 * (trial % 4), 40 + trial % 60));
    } else if (trial % 3 == 1) {  // a comb: one loop with many teeth, a hole in its back
      Polygon comb{{-0.9, -0.9}, {0.9, -0.9}};
      const int teeth = 10 + trial % 30;
      const double w = 1.8 / teeth;
      for (int t = teeth; t-- > 0;) {  // tooth t: [x0 + w/2, x0 + w] x [-0.5, 0.9]
        const double x0 = -0.9 + t * w;
        comb.insert(comb.end(), {{x0 + w, 0.9}, {x0 + w / 2, 0.9}, {x0 + w / 2, -0.5}, {x0, -0.5}});
      }
      big.push_back(comb);
      big.push_back({{-0.1, -0.8}, {0.1, -0.8}, {0.1, -0.6}, {-0.1, -0.6}});
    } else {
      big.push_back(star(rng, {0, 0}, 0.9, 300 + trial));
    }
    CgalSet cbig;
    for (const Polygon& l : big) cbig.symmetric_difference(CgalSet(to_cgal(g, l)));
    const Region rbig = Region::from_loops(g, big);
    ASSERT_NEAR(rbig.area(), cgal_area(cbig), 1e-9) << trial;
    for (int k = 0; k < 6; ++k) {
      // Small operands: a star, or a box whose corners lie on the big outline's lattice.
      Polygon small;
      const Vec2 c{0.8 * u(rng), 0.8 * u(rng)};
      const double r = k % 2 ? 0.01 + 0.05 * std::fabs(u(rng)) : 0.2 * std::fabs(u(rng)) + 0.02;
      if (k % 3 == 2) {
        const Vec2 q{std::round(c.x * 20) / 20, std::round(c.y * 20) / 20};
        small = {q, {q.x + 0.05, q.y}, {q.x + 0.05, q.y + 0.1}, {q.x, q.y + 0.1}};
      } else {
        small = star(rng, c, r, 5 + int(rng() % 9));
      }
      const Region rs = Region::from_loops(g, {small});
      const CgalSet cs(to_cgal(g, small));
      CgalSet ci = cbig, cd = cbig, cds = cs;
      ci.intersection(cs);
      cd.difference(cs);
      cds.difference(cbig);
      const Region i1 = rbig.intersect(rs), i2 = rs.intersect(rbig), d1 = rbig.subtract(rs), d2 = rs.subtract(rbig),
                   d3 = rs.subtract_all({&rbig});
      EXPECT_NEAR(i1.area(), cgal_area(ci), 1e-9) << trial << "/" << k;
      EXPECT_NEAR(i2.area(), cgal_area(ci), 1e-9) << trial << "/" << k;
      EXPECT_NEAR(d1.area(), cgal_area(cd), 1e-9) << trial << "/" << k;
      EXPECT_NEAR(d2.area(), cgal_area(cds), 1e-9) << trial << "/" << k;
      EXPECT_NEAR(d3.area(), cgal_area(cds), 1e-9) << trial << "/" << k;
      // Points round the small operand: on the same side of the intersection as CGAL puts them
      // (points within a grid step of an edge are skipped: Clipper rounds new vertices).
      const BBox2 b = rs.bbox();
      std::uniform_real_distribution<double> px(b.x0 - 0.02, b.x1 + 0.02), py(b.y0 - 0.02, b.y1 + 0.02);
      for (int m = 0; m < 40; ++m) {
        const K::Point_2 q(px(rng), py(rng));
        const CGAL::Oriented_side side = ci.oriented_side(q);
        if (side == CGAL::ON_ORIENTED_BOUNDARY) continue;
        const Vec2 v{CGAL::to_double(q.x()), CGAL::to_double(q.y())};
        const Region square = Region::rectangle(g, v.x - 1e-9, v.y - 1e-9, v.x + 1e-9, v.y + 1e-9);
        if (square.subtract(i1).empty() || square.intersect(i1).empty()) {
          EXPECT_EQ(i1.contains(v), side == CGAL::ON_POSITIVE_SIDE) << trial << "/" << k << " at " << v.x << ", " << v.y;
        }
      }
    }
  }
}

TEST(Region, ComponentsAndInteriorPoints) {
  const Grid g(1.0);
  // A square with a square hole and an island in the hole: two components.
  const Region r = Region::from_loops(g, {{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}},
                                          {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}},
                                          {{-0.2, -0.2}, {0.2, -0.2}, {0.2, 0.2}, {-0.2, 0.2}}});
  // Vertices snap to the grid (1.8e-12 here): area error <= perimeter * grid step.
  EXPECT_NEAR(r.area(), 4 - 1 + 0.16, 1e-10);
  const auto comps = r.components();
  ASSERT_EQ(comps.size(), 2u);
  double total = 0;
  for (const Region& c : comps) {
    total += c.area();
    const Vec2 p = c.interior_point();
    // Inside c and not near its boundary.
    const Region probe = Region::rectangle(g, p.x - 1e-6, p.y - 1e-6, p.x + 1e-6, p.y + 1e-6);
    EXPECT_NEAR(probe.intersect(c).area(), 4e-12, 1e-15);
  }
  EXPECT_NEAR(total, r.area(), 1e-10);
}

// The forest's trapezoids of a region, as the CTM makes them: the region's polygons cut into
// shared chains (src/methods/ctm/shared_chains.hpp), then the canonical decomposition
// (src/forest/trapezoids.hpp).
std::vector<forest::Trapezoid> trapezoids_of(const Region& r) {
  SharedChains shared(r.grid(), 1e-9);
  const std::vector<Polygon> loops = r.loops();
  const std::vector<std::vector<int>> vertices = shared.add_loops(loops);
  shared.build();
  std::vector<forest::Loop> boundary;
  for (const std::vector<int>& v : vertices) {
    forest::Loop fl;
    fl.chains = shared.loop_refs(v);
    fl.segments = forest::assemble_loop(shared.chains(), fl.chains);
    boundary.push_back(std::move(fl));
  }
  return forest::decompose_trapezoids(shared.chains(), boundary);
}

forest::Point at(const forest::Bezier& b, double t) {
  const double s = 1 - t, a = s * s * s, c = 3 * s * s * t, d = 3 * s * t * t, e = t * t * t;
  return {a * b.p[0].x + c * b.p[1].x + d * b.p[2].x + e * b.p[3].x,
          a * b.p[0].y + c * b.p[1].y + d * b.p[2].y + e * b.p[3].y};
}

// Integral of x dy along a cubic (3-point Gauss-Legendre: exact for the degree-5 integrand).
double x_dy(const forest::Bezier& b) {
  const double nodes[3] = {0.5 - 0.5 * std::sqrt(0.6), 0.5, 0.5 + 0.5 * std::sqrt(0.6)};
  const double weights[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};
  double sum = 0;
  for (int k = 0; k < 3; ++k) {
    const double t = nodes[k], s = 1 - t;
    const double dy = 3 * s * s * (b.p[1].y - b.p[0].y) + 6 * s * t * (b.p[2].y - b.p[1].y) +
                      3 * t * t * (b.p[3].y - b.p[2].y);
    sum += weights[k] * at(b, t).x * dy;
  }
  return sum;
}

// Area of a trapezoid as the integral of x dy around it: bottom, right side, top reversed, left
// side (a vertical side at x contributes x times its height).
double trapezoid_area(const forest::Trapezoid& t) {
  double a = 0;
  for (const auto& b : t.bottom) a += x_dy(b);
  for (const auto& b : t.top) a -= x_dy(b);
  a += t.x1 * (t.top.back().p[3].y - t.bottom.back().p[3].y);
  a -= t.x0 * (t.top.front().p[0].y - t.bottom.front().p[0].y);
  return a;
}

// Height of a left-to-right side at x.
double y_on(const std::vector<forest::Bezier>& side, double x) {
  for (const auto& b : side)
    if (x >= b.p[0].x && x <= b.p[3].x) return at(b, forest::segment_t_at_x(b, x)).y;
  return NAN;
}

TEST(TrapezoidDecompose, AreaAndPointLocationMatchThePolygons) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  const Grid g(1.0);
  for (int trial = 0; trial < 60; ++trial) {
    Region r = Region::from_loops(g, {star(rng, {0, 0}, 0.9, 7 + trial)});
    r = r.subtract(Region::from_loops(g, {star(rng, {u(rng) * 0.2, u(rng) * 0.2}, 0.3, 9)}));  // a hole
    r = r.unite(Region::from_loops(g, {star(rng, {u(rng), u(rng)}, 0.4, 5 + trial % 7)}));
    const std::vector<forest::Trapezoid> traps = trapezoids_of(r);
    double area = 0;
    for (const forest::Trapezoid& t : traps) {
      ASSERT_LT(t.x0, t.x1);
      ASSERT_FALSE(t.bottom.empty());
      ASSERT_FALSE(t.top.empty());
      for (const auto& b : t.bottom) EXPECT_LE(b.p[0].x, b.p[3].x);
      for (const auto& b : t.top) EXPECT_LE(b.p[0].x, b.p[3].x);
      area += trapezoid_area(t);
    }
    EXPECT_NEAR(area, r.area(), 1e-12) << trial;
    // Random points: inside the region iff inside exactly one trapezoid.
    for (int k = 0; k < 300; ++k) {
      const Vec2 p(u(rng), u(rng));
      int in_traps = 0;
      for (const forest::Trapezoid& t : traps)
        if (p.x > t.x0 && p.x < t.x1 && p.y > y_on(t.bottom, p.x) && p.y < y_on(t.top, p.x)) ++in_traps;
      const Region probe = Region::rectangle(g, p.x - 1e-9, p.y - 1e-9, p.x + 1e-9, p.y + 1e-9);
      const double cover = probe.intersect(r).area() / 4e-18;
      if (cover > 0.999) {
        EXPECT_EQ(in_traps, 1) << trial;
      }
      if (cover < 0.001) {
        EXPECT_EQ(in_traps, 0) << trial;
      }
    }
  }
}

// Two approximations of one circle (inscribed polygons of 40 and 41 sides) cross 80 times;
// their difference is a string of slivers no wider than the polygons' sagitta. without_slivers
// removes exactly those and keeps a real strip of the same length.
TEST(Region, WithoutSliversDropsCrossingApproximationsAndKeepsRealStrips) {
  const Grid g(1.0);
  auto polygon = [](int n, double r, double phase) {
    Polygon p;
    for (int k = 0; k < n; ++k) {
      const double t = phase + 2 * M_PI * k / n;
      p.push_back({r * std::cos(t), r * std::sin(t)});
    }
    return p;
  };
  const Region a = Region::from_loops(g, {polygon(40, 0.5, 0)});
  const Region b = Region::from_loops(g, {polygon(41, 0.5, 0.01)});
  const Region slivers = a.subtract(b);
  ASSERT_GT(slivers.components().size(), 10u);
  const double sagitta = 0.5 * (1 - std::cos(M_PI / 40));  // widest a sliver can be
  EXPECT_TRUE(slivers.without_slivers(sagitta).empty());
  // A ring of width 4 sagittas is kept whole.
  const Region ring = Region::from_loops(g, {polygon(40, 0.5, 0)}).subtract(Region::from_loops(g, {polygon(40, 0.5 - 4 * sagitta, 0)}));
  const Region kept = ring.without_slivers(sagitta);
  EXPECT_NEAR(kept.area(), ring.area(), 1e-15);
  // A hole thinner than the width is filled; the region around it stays.
  const Region holed = Region::rectangle(g, -0.4, -0.4, 0.4, 0.4).subtract(Region::rectangle(g, -0.3, 0, 0.3, 1e-4));
  EXPECT_NEAR(holed.without_slivers(1e-3).area(), 0.64, 1e-9);
}

}  // namespace
}  // namespace catoptric
