#include "scene/sphere_bvh.hpp"

#include <algorithm>
#include <cmath>

namespace catoptric {
namespace {
constexpr int kLeafSize = 4;

// Slab test: the entry distance of the ray into the box, or kNoHit if it misses before tmax.
inline double box_entry(const Vec3& lo, const Vec3& hi, const Vec3& o, const Vec3& inv,
                        double tmax) {
  double t0 = 0.0, t1 = tmax;
  for (int k = 0; k < 3; ++k) {
    double a = (lo[k] - o[k]) * inv[k];
    double b = (hi[k] - o[k]) * inv[k];
    if (a > b) std::swap(a, b);
    // A NaN (0 * inf, an axis-parallel ray on a slab plane) fails both tests: kept inside.
    if (a > t0) t0 = a;
    if (b < t1) t1 = b;
    if (t0 > t1) return kNoHit;
  }
  return t0;
}
}  // namespace

SphereBvh::SphereBvh(const std::vector<Sphere>& spheres) {
  for (const Sphere& s : spheres) {
    centers_.push_back(s.center);
    radii_.push_back(s.radius);
  }
  order_.resize(spheres.size());
  for (size_t i = 0; i < order_.size(); ++i) order_[i] = int(i);
  nodes_.reserve(2 * spheres.size() + 1);
  if (!order_.empty()) build(0, int(order_.size()));
}

int SphereBvh::build(int begin, int end) {
  Node node;
  node.lo = Vec3(INFINITY);
  node.hi = Vec3(-INFINITY);
  for (int i = begin; i < end; ++i) {
    const int s = order_[i];
    // A relative margin far above rounding, so the slab test never culls a true hit.
    const Vec3 pad(radii_[s] * (1 + 1e-9) + 1e-12 * glm::length(centers_[s]));
    node.lo = glm::min(node.lo, centers_[s] - pad);
    node.hi = glm::max(node.hi, centers_[s] + pad);
  }
  const int index = int(nodes_.size());
  nodes_.push_back(node);
  if (end - begin <= kLeafSize) {
    nodes_[index].first = begin;
    nodes_[index].count = end - begin;
    return index;
  }
  const Vec3 extent = node.hi - node.lo;
  const int axis =
      extent.x > extent.y ? (extent.x > extent.z ? 0 : 2) : (extent.y > extent.z ? 1 : 2);
  const int mid = (begin + end) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](int a, int b) { return centers_[a][axis] < centers_[b][axis]; });
  const int left = build(begin, mid);
  const int right = build(mid, end);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

Hit SphereBvh::nearest(const Ray& ray, int exclude) const {
  if (centers_.size() <= size_t(kLeafSize)) return nearest_brute_force(ray, exclude);
  const Vec3 inv(1.0 / ray.dir.x, 1.0 / ray.dir.y, 1.0 / ray.dir.z);
  Hit best;
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (box_entry(n.lo, n.hi, ray.origin, inv, best.t) == kNoHit) continue;
    if (n.count > 0) {
      for (int i = n.first; i < n.first + n.count; ++i) {
        const int s = order_[i];
        if (s == exclude) continue;
        const double t = ray_sphere_front(ray, centers_[s], radii_[s]);
        if (t < best.t) best = {s, t};
      }
      continue;
    }
    // Visit the nearer child first so the far one is usually culled by best.t.
    const Node& l = nodes_[n.left];
    const Node& r = nodes_[n.right];
    const double tl = box_entry(l.lo, l.hi, ray.origin, inv, best.t);
    const double tr = box_entry(r.lo, r.hi, ray.origin, inv, best.t);
    if (tl <= tr) {
      if (tr != kNoHit) stack[top++] = n.right;
      if (tl != kNoHit) stack[top++] = n.left;
    } else {
      if (tl != kNoHit) stack[top++] = n.left;
      stack[top++] = n.right;
    }
  }
  return best;
}

void SphereBvh::boxes_met(const Ray& ray, std::vector<int>& out) const {
  if (nodes_.empty()) return;
  const Vec3 inv(1.0 / ray.dir.x, 1.0 / ray.dir.y, 1.0 / ray.dir.z);
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (box_entry(n.lo, n.hi, ray.origin, inv, INFINITY) == kNoHit) continue;
    if (n.count > 0) {
      for (int i = n.first; i < n.first + n.count; ++i) out.push_back(order_[i]);
      continue;
    }
    stack[top++] = n.right;
    stack[top++] = n.left;
  }
}

Hit SphereBvh::nearest_brute_force(const Ray& ray, int exclude) const {
  Hit best;
  for (int s = 0; s < int(centers_.size()); ++s) {
    if (s == exclude) continue;
    const double t = ray_sphere_front(ray, centers_[s], radii_[s]);
    if (t < best.t) best = {s, t};
  }
  return best;
}

}  // namespace catoptric
