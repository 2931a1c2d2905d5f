// Point reflection in a sphere (Alhazen's problem): where on a mirror sphere does a ray from
// the eye reflect to a given point? The closed form of geometry-notes section 3, a quartic in
// the plane through the eye, the target and the centre, with every root polished by Newton and
// checked against the law of reflection. Also the chain version (several mirrors in a row),
// solved by Newton on Fermat's path.
#pragma once

#include <array>
#include <vector>

#include "core/vec.hpp"

namespace catoptric {

class Camera;

// The eye: a point (perspective) or a direction to infinity (orthographic projection).
struct Viewpoint {
  Vec3 point{0.0};       // the eye, when !at_infinity
  Vec3 toward_eye{0.0};  // unit direction from the scene to the eye, when at_infinity
  bool at_infinity = false;

  static Viewpoint at(const Vec3& eye) { return {eye, Vec3(0.0), false}; }
  static Viewpoint from_direction(const Vec3& toward_eye) {
    return {Vec3(0.0), normalize(toward_eye), true};
  }
  // The camera's eye: its eye point, or -forward for an orthographic camera.
  static Viewpoint of(const Camera& camera);

  // Unit direction of the eye ray arriving at x (from the eye towards x).
  Vec3 ray_direction_to(const Vec3& x) const {
    return at_infinity ? -toward_eye : normalize(x - point);
  }
  // 1 / distance from x to the eye (0 at infinity).
  double inverse_distance(const Vec3& x) const { return at_infinity ? 0.0 : 1 / length(point - x); }
};

struct MirrorSolution {
  Vec3 point;       // on the sphere
  Vec3 normal;      // outward unit normal there
  double residual;  // |reflect(d_in, n) - d_out| of the unit directions (about the angle error)
};

// At most one solution exists for a sphere (the tests confirm this on 10^5 configurations);
// the fixed capacity only keeps the interface honest about "every solution" without a heap.
struct MirrorSolutions {
  int count = 0;
  std::array<MirrorSolution, 4> s{};
  bool empty() const { return count == 0; }
  const MirrorSolution& operator[](int i) const { return s[i]; }
  const MirrorSolution* begin() const { return s.data(); }
  const MirrorSolution* end() const { return s.data() + count; }
};

// Every point M on the sphere (center, radius) at which a ray from `eye` reflects to `target`
// by the law of reflection with both rays outside the sphere: the eye and the target both lie
// strictly on the outer side of the tangent plane at M (a margin of 1e-13 in the cosine is
// allowed for rounding, so exactly grazing solutions may be reported).
//
// Preconditions: eye and target outside the sphere (else: no solution).
//
// Degenerate cases (the plane through eye, target and centre is undefined):
//  - target on the ray from the centre through the eye (same side, including target == eye):
//    one solution, the point of the sphere facing the eye (the ray goes straight back);
//  - target on the opposite ray (directly behind the sphere): no solution. The quartic's
//    solutions form a circle there, but every point of it has the eye or the target behind
//    its tangent plane: the target is in the sphere's shadow.
// Near-collinear inputs are continuous with these (no special case is needed for them).
//
// The target is unreachable exactly when it is in the shadow of the sphere (the segment from
// eye to target, or for an orthographic eye the half-line from the target towards the eye,
// meets the ball): then the result is empty.
MirrorSolutions mirror_point(const Vec3& center, double radius, const Viewpoint& eye,
                             const Vec3& target);
inline MirrorSolutions mirror_point(const Vec3& center, double radius, const Vec3& eye,
                                    const Vec3& target) {
  return mirror_point(center, radius, Viewpoint::at(eye), target);
}
// The orthographic variant: the eye at infinity in direction `toward_eye`.
inline MirrorSolutions mirror_point_orthographic(const Vec3& center, double radius,
                                                 const Vec3& toward_eye, const Vec3& target) {
  return mirror_point(center, radius, Viewpoint::from_direction(toward_eye), target);
}

// |reflect(d_in, n) - d_out| at a point M of the sphere (0 for an exact reflection).
double reflection_residual(const Vec3& center, double radius, const Viewpoint& eye,
                           const Vec3& point, const Vec3& target);
// The residual a double-precision solution can be expected to reach: rounding of M (whose
// error grows with |center| + radius) seen from the eye and the target. mirror_point's
// solutions are guaranteed (and tested) to satisfy residual <= reflection_tolerance.
double reflection_tolerance(const Vec3& center, double radius, const Viewpoint& eye,
                            const Vec3& point, const Vec3& target);

// The same problem in its plane, for callers that already work in one (the rotating-plane
// contour method). Unit sphere at the origin, eye at angle 0 and distance 1/inv_eye_dist
// (inv_eye_dist = 0: at infinity), target at angle beta in [0, pi] and distance
// 1/inv_target_dist. Writes the angles of the valid mirror points (in (0, beta)) to `t`;
// returns how many (0 or 1 in practice, at most 4).
int planar_mirror_angles(double inv_eye_dist, double inv_target_dist, double beta, double* t);

// A chain of point reflections: the ray leaves the eye, reflects off spheres[0], then
// spheres[1], ..., and finally reaches `target`. Unknowns are the n mirror points; the
// equations are the law of reflection at each (the tangential gradient of the path length,
// Fermat's principle), solved by Newton's method with a damped step. `initial` gives a start
// (e.g. the parent chain's solution, extended); when it is empty the start is built level by
// level with mirror_point. Succeeds when every residual is below reflection_tolerance and
// every ray leaves its mirror on the outer side.
struct ChainSolution {
  bool ok = false;
  std::vector<Vec3> points;  // one per mirror
  double max_residual = 0;   // largest reflection residual along the chain
  int iterations = 0;
};
struct MirrorSphere {
  Vec3 center;
  double radius;
};
ChainSolution mirror_chain(const Viewpoint& eye, const std::vector<MirrorSphere>& spheres,
                           const Vec3& target, const std::vector<Vec3>& initial = {});

}  // namespace catoptric
