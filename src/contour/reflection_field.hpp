// The forced ray chain of a reflection string, as functions on the image plane.
//
// For the string S0 S1 .. Sn (S0 seen in S1 .. seen in Sn, Sn seen directly) the eye ray through
// (x, y) is made to hit Sn, then S(n-1), .., then S0, ignoring every other sphere
// (geometry-notes section 1). Membership of R(S0..Sn) is a sequence of "stages", each a smooth
// function that must be negative:
//   stage 0        the search window (a box in the image plane; max(|x-cx|-hx, |y-cy|-hy));
//   stage 1        the eye ray's distance (as a half-line) to the centre of Sn, minus its radius;
//   stage k        the (k-1)-th mirror ray's distance to the centre of S(n-k+1) minus its radius;
//   stage n + 1    g = the last mirror ray's distance to S0's centre minus S0's radius.
// Stage k is defined only where stages 0..k-1 are negative (the chain exists up to there).
// R(parent) = stages 0..n negative; R(string) = all stages negative. The boundary of the region is
// the zero set of whichever stage switches there, so the parent's outline is a zero set too.
//
// Values and gradients come from the same template code, gradients by forward differentiation
// (exact up to round-off; no difference step). Near a grazing hit on Sk the later stages have a
// square-root singularity: their gradient grows without bound (the tracer copes by switching to
// the grazing stage, whose own gradient stays finite).
#pragma once

#include <string>
#include <vector>

#include "core/vec.hpp"
#include "scene/camera.hpp"
#include "scene/scene.hpp"

namespace catoptric {

struct Box2 {
  Vec2 lo, hi;
  Vec2 center() const { return 0.5 * (lo + hi); }
  Vec2 half() const { return 0.5 * (hi - lo); }
};

// Sphere indices of a reflection string in string order, S0 first (reflected sphere) and Sn
// last (seen directly). Names are single characters when every sphere name is one character,
// else dot-separated. Throws InputError("string \"..\": reason") for an unknown name, the same
// sphere twice in a row, an empty string or a level above 16.
std::vector<int> parse_reflection_string(const Scene& scene, const std::string& text);
std::string format_reflection_string(const Scene& scene, const std::vector<int>& spheres);

// Bounding box of the projection of a sphere (exact for an ellipse; with `bounded` false when
// the projection is unbounded, i.e. the sphere reaches behind the eye plane, in which case the
// box is the image rectangle enlarged 4 times).
Box2 projected_sphere_box(const Camera& camera, const Sphere& sphere, bool& bounded);

class ReflectionField {
 public:
  // `string` in string order (S0 first). `window` bounds the search (stage 0).
  ReflectionField(const Scene& scene, std::vector<int> string, Box2 window);
  // Window = projected_sphere_box of Sn enlarged by 1 %.
  ReflectionField(const Scene& scene, std::vector<int> string);

  int level() const { return int(string_.size()) - 1; }
  int stage_count() const { return int(string_.size()) + 1; }
  int child_stage() const { return stage_count() - 1; }
  const Box2& window() const { return window_; }
  const Camera& camera() const { return camera_; }
  const std::vector<int>& string() const { return string_; }
  // Typical image-plane length used for relative tolerances: the window's half height.
  double scale() const;

  // Index of the first stage that is >= 0 at p, or -1 when p is in the region. `value`, if
  // given, receives that stage's value (or the child stage's value when inside).
  int first_failing(Vec2 p, double* value = nullptr) const;
  bool inside(Vec2 p) const { return first_failing(p) < 0; }
  // In the parent region: every stage but the child's negative.
  bool in_parent(Vec2 p) const;

  // Value and gradient of stage k at p; false (and nothing written) where stage k is not
  // defined because an earlier stage is >= 0.
  bool stage(int k, Vec2 p, double& value, Vec2& grad) const;
  // All stages that are defined at p, in order: values and gradients; returns how many.
  int stages(Vec2 p, double* values, Vec2* grads) const;

  // g of the notes (the child stage) with its gradient; false where the parent chain misses.
  bool g(Vec2 p, double& value, Vec2& grad) const { return stage(child_stage(), p, value, grad); }

  // Newton's method onto the zero set of stage k from p: p <- p - v grad / |grad|^2 until the
  // step is below `tol` (image-plane units). False when the stage becomes undefined or the
  // iteration does not settle in 40 steps.
  bool project_to_stage(int k, Vec2& p, double tol) const;

 private:
  template <class T>
  int run(const T& x, const T& y, int upto, T* values) const;

  Scene scene_;
  Camera camera_;
  std::vector<int> string_;
  std::vector<int> hit_order_;  // Sn, .., S0: the order the chain meets them
  Box2 window_;
};

}  // namespace catoptric
