// The independent oracle: a plain double-precision mirror tracer and area sampler written from
// shared/spec/scene-format.md (camera and image plane, law of reflection, flat and phong
// shading) and the reading of docs/scene-semantics.md where the spec is silent (only
// front-surface hits count, so an orthographic ray starting inside a sphere does not see it).
// It shares no code with src/: not the camera, not the intersection, not the shading, not the
// sampler. Slow and simple on purpose (every ray tests every sphere, recursion as written).
#pragma once

#include <limits>
#include <vector>

#include "oracle/oracle_scene.hpp"

namespace catoptric::oracle {

inline constexpr double kMiss = std::numeric_limits<double>::infinity();

struct ORay {
  V3 origin, dir;  // dir of unit length
};

// The spec's image-plane basis: f = normalize(look_at - eye), r = normalize(f x up), u = r x f,
// h = tan(fov/2) or height/2, w = h * width / height.
struct Basis {
  V3 f, r, u;
  double w, h;
};
Basis camera_basis(const OScene& scene);

// Distance along the ray to the sphere's front surface, or kMiss: the ray must start outside
// the sphere and enter it at a positive distance.
double front_hit(const ORay& ray, const V3& center, double radius);

// d - 2 (d . n) n for a unit normal n.
V3 mirror(const V3& d, const V3& n);

class Tracer {
 public:
  explicit Tracer(OScene scene);
  const OScene& scene() const { return scene_; }
  const Basis& basis() const { return basis_; }

  // The eye ray through image-plane point (x, y).
  ORay eye_ray(double x, double y) const;
  // Nearest sphere hit at positive distance, skipping sphere `skip`; -1 if the ray escapes.
  int nearest(const ORay& ray, int skip, double& t) const;
  // The colour of the eye ray through (x, y) (point sampling), to max_depth levels.
  V3 colour_at(double x, double y) const;
  // Whether the eye ray through (x, y), forced to hit str.back(), then str[size - 2], ...,
  // str[0] (the reflected sphere first in the string, the one seen directly last) with every
  // other sphere ignored, meets each of them: membership of the reflection's forced region.
  bool forced_chain(const std::vector<int>& str, double x, double y) const;

 private:
  V3 trace(const ORay& ray, int level, int skip) const;
  V3 surface(const OSphere& s, const V3& n, const V3& mirror_dir) const;
  OScene scene_;
  Basis basis_;
  std::vector<V3> light_dirs_;  // unit
};

// The area sampler: N x N sub-pixel centres on a regular grid over each pixel's square of side
// 2h/H (the midpoint rule for the pixel's mean colour), unclamped. Rows top to bottom, RGB.
std::vector<double> render(const Tracer& tracer, int width, int height, int n);

// The project's accuracy bar (docs/ctm.md): with values clamped to [0, 1], the mean absolute
// difference over all pixels and channels at most 1/255, and at least 99% of the pixels with
// every channel within 4/255.
struct BarCheck {
  double mean = 0, within_4 = 0, max = 0;
  bool met() const { return mean <= 1.0 / 255 && within_4 >= 0.99; }
};
BarCheck bar_check(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace catoptric::oracle
