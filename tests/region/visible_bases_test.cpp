// visible_bases (region/reflection_children.hpp) against brute force: each base sphere's visible
// part, cut by its front neighbours only, must be what the growing union of everything in front
// leaves (the rule the scan-plane method used until 2026-12-24), and the eye rays must agree:
// a sample well inside a visible part hits that sphere first. The exact siblings' rule
// (subtract_hidden_by_siblings, whose pairs also come from a box intersection) must give the
// same parts, the same on one thread and two.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "region/reflection_children.hpp"
#include "region/traced_region.hpp"
#include "scene/camera.hpp"
#include "scene/random_scene.hpp"
#include "scene/scene_load.hpp"
#include "test_support.hpp"
#include "zoom_family.hpp"

namespace catoptric {
namespace {

void check_scene(const Scene& scene, const std::string& name) {
  const Camera cam(scene);
  const Grid grid(cam.half_height());
  const double tol = 0.25 * 2 * cam.half_height() / scene.height;
  const double m = 4 * tol;
  const Box2 win{{-cam.half_width() - m, -cam.half_height() - m},
                 {cam.half_width() + m, cam.half_height() + m}};
  const Region image = Region::rectangle(grid, win.lo.x, win.lo.y, win.hi.x, win.hi.y);
  const std::vector<Region> outlines =
      base_regions(scene, cam, win, grid, tol, kDefaultLatticeCells, 2);
  const std::vector<VisibleBase> fast = visible_bases(scene, outlines, image, 2);
  const std::vector<int> order = base_sphere_order(scene);
  ASSERT_EQ(fast.size(), order.size()) << name;

  // Brute force: everything in front, united one sphere at a time.
  Region covered(grid);
  int overlapped = 0;
  for (size_t k = 0; k < order.size(); ++k) {
    ASSERT_EQ(fast[k].sphere, order[k]) << name;
    const Region r = outlines[size_t(order[k])].intersect(image);
    const Region slow = r.subtract(covered);
    if (slow.area() < r.area()) ++overlapped;
    covered = covered.unite(r);
    // Both are exact boolean operations on the same fixed-point loops: they may differ only by
    // the grid's rounding of the vertices Clipper makes at crossings.
    const double differ =
        fast[k].visible.subtract(slow).area() + slow.subtract(fast[k].visible).area();
    EXPECT_LE(differ, 1e-9 * image.area()) << name << ": sphere " << order[k];
  }
  EXPECT_GT(overlapped, 0) << name << ": no sphere hides another, so nothing was tested";

  // The eye rays: a sample inside a visible part, away from its outline, meets that sphere first.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  int inside = 0;
  for (int i = 0; i < 4000; ++i) {
    const Vec2 p{u(rng) * cam.half_width(), u(rng) * cam.half_height()};
    const Ray ray = cam.eye_ray(p.x, p.y);
    int first = -1;
    double best = kNoHit;
    for (int s = 0; s < int(scene.spheres.size()); ++s) {
      const double t =
          ray_sphere_front(ray, scene.spheres[size_t(s)].center, scene.spheres[size_t(s)].radius);
      if (t < best) best = t, first = s;
    }
    for (const VisibleBase& b : fast) {
      // 2 tol: the traced outlines lie within tol of the true ones.
      bool near_edge = false;
      for (const Vec2 d :
           {Vec2{2 * tol, 0}, Vec2{-2 * tol, 0}, Vec2{0, 2 * tol}, Vec2{0, -2 * tol}})
        near_edge = near_edge || b.visible.contains(p + d) != b.visible.contains(p);
      if (near_edge || !b.visible.contains(p)) continue;
      EXPECT_EQ(b.sphere, first) << name << " at (" << p.x << ", " << p.y << ")";
      ++inside;
    }
  }
  EXPECT_GT(inside, 100) << name;

  // The exact siblings' rule (one forced ray per overlap piece decides which base sphere is in
  // front: mpa's and mzm's bases) must give the same parts, on any number of threads.
  std::vector<ChildRegion> bases, bases_one_thread;
  for (size_t s = 0; s < outlines.size(); ++s) bases.push_back({int(s), outlines[s].intersect(image), 0.0});
  bases_one_thread = bases;
  subtract_hidden_by_siblings(scene, cam, {}, bases, 2);
  subtract_hidden_by_siblings(scene, cam, {}, bases_one_thread, 1);
  for (const VisibleBase& b : fast) {
    const Region& exact = bases[size_t(b.sphere)].region;
    const double differ = exact.subtract(b.visible).area() + b.visible.subtract(exact).area();
    EXPECT_LE(differ, 1e-9 * image.area()) << name << ": sphere " << b.sphere << " by the overlap pieces' rays";
    EXPECT_EQ(exact.loops().size(), bases_one_thread[size_t(b.sphere)].region.loops().size()) << name;
    EXPECT_EQ(exact.area(), bases_one_thread[size_t(b.sphere)].region.area()) << name << ": thread count changed sphere " << b.sphere;
  }
}

TEST(VisibleBases, FrontNeighboursCutAsTheUnionOfEverythingInFront) {
  check_scene(load_scene_file(test::source_path("samples/molecule.json")).scene, "molecule");
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    RandomSceneOptions o;
    o.spheres = 40;
    o.width = o.height = 256;
    o.orthographic = seed == 4;
    check_scene(random_scene(seed, o), "random-" + std::to_string(seed));
  }
  check_scene(test::tight_cluster(0.02, 3, 256), "tight cluster");
}

}  // namespace
}  // namespace catoptric
