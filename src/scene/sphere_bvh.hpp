// Nearest-hit queries against the scene's spheres: a bounding-volume hierarchy whose answers
// are identical to a brute-force scan (tests/render/sphere_bvh_test.cpp checks this). Used by
// the ray tracer and by the region search's leaf samples (region/child_search.cpp).
#pragma once

#include <vector>

#include "core/ray.hpp"
#include "scene/scene.hpp"

namespace catoptric {

struct Hit {
  int sphere = -1;  // -1: the ray escapes
  double t = kNoHit;
};

class SphereBvh {
 public:
  explicit SphereBvh(const std::vector<Sphere>& spheres);

  // Nearest front-surface hit at positive distance, ignoring sphere `exclude` (the mirror the
  // ray leaves from; a convex mirror cannot see itself).
  Hit nearest(const Ray& ray, int exclude) const;

  // The same answer by scanning every sphere: the oracle for nearest().
  Hit nearest_brute_force(const Ray& ray, int exclude) const;

  // Appends to `out` every sphere whose box (the sphere grown by a margin far above rounding)
  // the half-line from ray.origin along ray.dir meets: every sphere the half-line passes
  // through, and some it misses. In no particular order.
  void boxes_met(const Ray& ray, std::vector<int>& out) const;

 private:
  struct Node {
    Vec3 lo, hi;
    int first = 0, count = 0;  // leaf: range of order_
    int left = -1, right = -1;  // inner node: children (count == 0)
  };
  int build(int begin, int end);

  std::vector<Vec3> centers_;
  std::vector<double> radii_;
  std::vector<int> order_;
  std::vector<Node> nodes_;
};

}  // namespace catoptric
