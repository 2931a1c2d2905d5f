// The importer's geometry against brute force: contacts and the largest scale from the cell
// list against all pairs, principal axes against M v = lambda v, the framing against the
// camera's own projection, and beads against the disjointness rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "import/beads.hpp"
#include "import/cell_grid.hpp"
#include "import/framing.hpp"
#include "import/sphere_contacts.hpp"
#include "scene/camera.hpp"

namespace catoptric::import {
namespace {

struct RandomSpheres {
  std::vector<Vec3> centres;
  std::vector<double> radii;
};

// Atom-like density: n points in a box of side L, radii between r_lo and r_hi.
RandomSpheres random_spheres(unsigned seed, int n, double side, double r_lo, double r_hi) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(-side / 2, side / 2), rad(r_lo, r_hi);
  RandomSpheres s;
  for (int i = 0; i < n; ++i) {
    s.centres.emplace_back(pos(rng), pos(rng), pos(rng));
    s.radii.push_back(rad(rng));
  }
  return s;
}

std::vector<std::pair<int, int>> brute_contacts(const RandomSpheres& s, double gap_fraction) {
  std::vector<std::pair<int, int>> out;
  for (size_t i = 0; i < s.centres.size(); ++i)
    for (size_t j = i + 1; j < s.centres.size(); ++j) {
      const double d = length(s.centres[i] - s.centres[j]);
      if (d - (s.radii[i] + s.radii[j]) <= gap_fraction * std::min(s.radii[i], s.radii[j]))
        out.emplace_back(int(i), int(j));
    }
  return out;
}

TEST(ImportGeometry, ContactsMatchBruteForce) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    // From sparse to crowded; one box so small that every pair is a neighbour.
    const double side = seed == 6 ? 0.5 : 4.0 + 6.0 * seed;
    const RandomSpheres s = random_spheres(seed, 800, side, 0.05, 0.9);
    for (double gap : {0.0, 0.02, 0.5}) {
      std::vector<std::pair<int, int>> grid;
      for (const Contact& c : find_contacts(s.centres, s.radii, gap)) {
        grid.emplace_back(c.a, c.b);
        EXPECT_DOUBLE_EQ(c.distance, length(s.centres[size_t(c.a)] - s.centres[size_t(c.b)]));
      }
      EXPECT_EQ(grid, brute_contacts(s, gap)) << "seed " << seed << " gap " << gap;
    }
  }
}

TEST(ImportGeometry, LargestScaleIsTightAgainstBruteForce) {
  for (unsigned seed = 11; seed <= 15; ++seed) {
    RandomSpheres s = random_spheres(seed, 500, 25.0, 1.0, 2.0);  // unit radii like vdW radii
    for (double gap : {0.0, 0.02}) {
      const ScaleLimit lim = largest_scale(s.centres, s.radii, 0.5, gap);
      ASSERT_GT(lim.scale, 0);
      ASSERT_LE(lim.scale, 0.5);
      // Brute force: the supremum of scales that keep every gap, capped at 0.5.
      double best = 0.5;
      for (size_t i = 0; i < s.centres.size(); ++i)
        for (size_t j = i + 1; j < s.centres.size(); ++j)
          best = std::min(best,
                          length(s.centres[i] - s.centres[j]) /
                              (s.radii[i] + s.radii[j] + gap * std::min(s.radii[i], s.radii[j])));
      EXPECT_NEAR(lim.scale, best, 1e-12 * best) << "seed " << seed;
      if (lim.limit.a >= 0) {
        const size_t a = size_t(lim.limit.a), b = size_t(lim.limit.b);
        EXPECT_NEAR(length(s.centres[a] - s.centres[b]) /
                        (s.radii[a] + s.radii[b] + gap * std::min(s.radii[a], s.radii[b])),
                    lim.scale, 1e-12);
      }
    }
  }
}

TEST(ImportGeometry, CellGridNearQueriesMatchBruteForce) {
  const RandomSpheres s = random_spheres(21, 600, 12.0, 0.1, 0.2);
  const CellGrid grid(s.centres, 1.3);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> pos(-9, 9);  // some queries outside the points' box
  for (int q = 0; q < 200; ++q) {
    const Vec3 p(pos(rng), pos(rng), pos(rng));
    std::vector<int> got, want;
    grid.for_each_near(p, [&](int i, double) { got.push_back(i); });
    for (size_t i = 0; i < s.centres.size(); ++i)
      if (length(s.centres[i] - p) <= 1.3) want.push_back(int(i));
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, want);
  }
}

TEST(ImportGeometry, PrincipalAxesAreEigenvectorsInDecreasingOrder) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int t = 0; t < 50; ++t) {
    glm::dmat3 a;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j <= i; ++j) a[i][j] = a[j][i] = u(rng);
    const glm::dmat3 v = principal_axes(a);
    double previous = INFINITY;
    for (int k = 0; k < 3; ++k) {
      const Vec3 e = v[k];
      EXPECT_NEAR(length(e), 1.0, 1e-12);
      const double lambda = dot(e, a * e);
      EXPECT_NEAR(length(a * e - lambda * e), 0.0, 1e-9) << "column " << k;
      EXPECT_LE(lambda, previous + 1e-12);
      previous = lambda;
    }
    EXPECT_NEAR(glm::determinant(v), 1.0, 1e-12);
  }
}

// Every sampled point of every sphere projects inside the picture, and the long axis of a
// rod-like molecule runs along the screen's x.
TEST(ImportGeometry, FramingKeepsEverySphereInViewWithTheLongAxisHorizontal) {
  std::mt19937 rng(8);
  std::normal_distribution<double> g(0, 1);
  const Vec3 rod = normalize(Vec3(0.3, -0.8, 0.52));
  for (const Vec3 view : {Vec3(0, 0, 0), Vec3(30, 45, 10), Vec3(0, 90, 0)}) {
    std::vector<Vec3> centres;
    std::vector<double> radii;
    for (int i = 0; i < 300; ++i) {
      centres.push_back(Vec3(5, -3, 2) + 12.0 * g(rng) * rod + Vec3(g(rng), g(rng), g(rng)));
      radii.push_back(0.3 + 0.1 * (i % 3));
    }
    const Framing f = frame_spheres(centres, radii, view, 0, 0);
    Scene scene;
    scene.camera = f.camera;
    scene.width = f.width;
    scene.height = f.height;
    const Camera cam(scene);
    if (view == Vec3(0, 0, 0)) {
      EXPECT_GT(std::fabs(dot(cam.right(), rod)), 0.99);
      EXPECT_GE(f.width, f.height);
    }
    double used_x = 0, used_y = 0;
    for (size_t i = 0; i < centres.size(); ++i)
      for (int k = 0; k < 26; ++k) {
        const Vec3 d = normalize(Vec3(g(rng), g(rng), g(rng)));
        const Vec2 p = cam.project(centres[i] + radii[i] * d);
        ASSERT_LE(std::fabs(p.x), cam.half_width());
        ASSERT_LE(std::fabs(p.y), cam.half_height());
        used_x = std::max(used_x, std::fabs(p.x) / cam.half_width());
        used_y = std::max(used_y, std::fabs(p.y) / cam.half_height());
      }
    // Not lost in the middle either: the tighter direction is filled to within the margin.
    EXPECT_GT(std::max(used_x, used_y), 0.75)
        << "view " << view.x << "," << view.y << "," << view.z;
  }
}

TEST(ImportGeometry, BeadsLieOnTheirBondsAndKeepEveryGap) {
  // A crowded random "molecule": bonds between all close pairs, so strings cross other balls.
  const RandomSpheres s = random_spheres(31, 150, 9.0, 0.3, 0.45);
  std::vector<Sphere> atoms;
  for (size_t i = 0; i < s.centres.size(); ++i)
    atoms.push_back(make_sphere("a" + std::to_string(i), s.centres[i], s.radii[i], {1, 1, 1}, 0.3));
  // Drop atoms that touch (the importer refuses those before placing beads).
  std::vector<Sphere> disjoint;
  for (const Sphere& a : atoms)
    if (std::all_of(disjoint.begin(), disjoint.end(), [&](const Sphere& b) {
          return length(a.center - b.center) > 1.05 * (a.radius + b.radius);
        }))
      disjoint.push_back(a);
  std::vector<Bond> bonds;
  for (int i = 0; i < int(disjoint.size()); ++i)
    for (int j = i + 1; j < int(disjoint.size()); ++j)
      if (length(disjoint[size_t(i)].center - disjoint[size_t(j)].center) < 2.2)
        bonds.push_back({i, j});
  ASSERT_GT(bonds.size(), 50u);
  const BeadResult r = place_beads(disjoint, bonds, 0.07, 0.02);
  ASSERT_GT(r.beads.size(), 100u);
  std::vector<Sphere> all = disjoint;
  all.insert(all.end(), r.beads.begin(), r.beads.end());
  for (size_t i = 0; i < all.size(); ++i)
    for (size_t j = i + 1; j < all.size(); ++j) {
      const double gap = length(all[i].center - all[j].center) - all[i].radius - all[j].radius;
      ASSERT_GE(gap, 0.02 * std::min(all[i].radius, all[j].radius))
          << all[i].name << " " << all[j].name;
    }
  for (const Sphere& b : r.beads) {
    const size_t us = b.name.find('_');
    const Bond& bond = bonds[std::stoul(b.name.substr(1, us - 1))];
    const Vec3 pa = disjoint[size_t(bond.a)].center, pb = disjoint[size_t(bond.b)].center;
    const double t = dot(b.center - pa, pb - pa) / dot(pb - pa, pb - pa);
    EXPECT_NEAR(length(pa + t * (pb - pa) - b.center), 0.0, 1e-9);
    EXPECT_GT(t, 0);
    EXPECT_LT(t, 1);
    EXPECT_LE(b.radius, 0.07);
  }
  EXPECT_GT(r.dropped, 0);  // the crowding did happen: the test saw the drop path
}

}  // namespace
}  // namespace catoptric::import
