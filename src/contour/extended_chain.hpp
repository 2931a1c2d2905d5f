// A forced ray chain evaluated at single image points, extended through its misses so that the
// gap of a candidate sphere is a continuous function on the whole image plane.
//
// Inside R(S0 .. Sn) the chain is the true one: the eye ray meets Sn, is reflected, ..., and
// leaves S0. Where a ray of the chain misses a sphere it passes it unchanged, starting again
// from its point of closest approach. At a grazing hit the two rules agree (the hit point is the
// point of closest approach and the normal is perpendicular to the ray), so the extended
// mirror ray, and with it gap_X(p) = distance(ray half-line, c_X) - r_X, is continuous across
// the outline of R(S0 .. Sn). The reflection region of the child X S0 .. Sn is then
// { p : gap_X(p) < 0 } within R(S0 .. Sn): one level set, with no stages, whose contour may be
// traced past the parent's outline and clipped to the parent's polygon exactly.
#pragma once

#include <vector>

#include "core/ray.hpp"
#include "scene/camera.hpp"
#include "scene/scene.hpp"

namespace catoptric {

class ExtendedChain {
 public:
  // `chain` in string order (S0 first); empty for the eye rays themselves.
  ExtendedChain(const Scene& scene, const Camera& camera, std::vector<int> chain);

  // The extended ray leaving S0 for image point p; `exists` (if given) tells whether the true
  // chain exists there (every sphere hit).
  Ray ray(Vec2 p, bool* exists = nullptr) const;
  // gap_X at p, for the ray `ray(p)` computed once for several candidates.
  double gap(const Ray& ray, int sphere) const;
  // gap_X at p with its gradient (forward differentiation of the same code).
  double gap(Vec2 p, int sphere, Vec2& gradient) const;
  double gap(Vec2 p, int sphere) const { return gap(ray(p), sphere); }

  // The function whose zero set is the outline of the child X's region: max(gap_X, e) with
  // both terms about image-plane distances, so that it does not depend on the scene's scale:
  // gap_X over its gradient's length, and e how far p lies outside R(S0 .. Sn) (for each
  // sphere of the chain, how far the ray misses it, over that miss's gradient length; the
  // largest). So { outline < 0 } is R(X S0 .. Sn) exactly, and its boundary is made of pieces
  // of gap_X = 0 and of the parent's outline. `active` (if given) receives which term is the
  // largest: -1 for gap_X, k for the chain's k-th sphere in the order the ray meets them.
  double outline(Vec2 p, int sphere, Vec2& gradient, int* active = nullptr) const;
  // A value with the sign of outline(p, sphere, ...) (negative exactly where it is), without
  // the gradient: a third of its cost where the chain exists at p, outline() itself elsewhere.
  double outline_sign(Vec2 p, int sphere) const;
  // The longest chain (a scene has at most 16 levels); the constructor throws past it.
  static constexpr int kMaxChain = 17;

  const std::vector<int>& chain() const { return chain_; }
  const Scene& scene() const { return scene_; }
  const Camera& camera() const { return camera_; }

 private:
  const Scene& scene_;
  const Camera& camera_;
  std::vector<int> chain_;
};

}  // namespace catoptric
