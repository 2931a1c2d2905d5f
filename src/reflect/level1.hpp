// The basic reflection (level 1) of sphere S in mirror sphere O by the thesis's numerical
// algorithm (section 4.3.2): planes through the axis (the line through the eye and O's centre;
// for an orthographic camera the view direction through O's centre) are rotated about it, and
// in each the problem is two-dimensional: find the mirror points whose reflected rays are
// tangent to S's section circle.
//
// Image-plane coordinates are the scene spec's (Camera::project). The region R(SO) is the set
// of image points whose eye ray hits O and whose mirror ray (as a half-line) then hits S,
// ignoring all other spheres and ignoring S's own occlusion of O; it lies inside R(O).
//
// Per half-plane (angle phi about the axis, mirror points at angle theta in [0, theta_rim]
// from the point facing the eye) the region is one interval [lo, hi] or empty: the reflected
// half-lines of a convex mirror do not cross outside it and fill everything but the shadow,
// so the rays that meet S's (convex) section form an interval, cut where S straddles the
// shadow boundary. Which ends are tangencies, the axis or the rim (O's outline) follows from
// three exact tests (docs/reflect-primitives.md gives the case analysis and proofs):
//   axis ray hits S  -> [0, tangency]               (then no rim contact anywhere)
//   rim ray hits S   -> [tangency, rim]
//   neither          -> [tangency, tangency] around the ray through the section's centre
//                       (its mirror point by planar_mirror_angles), or empty.
// Every root is bracketed by a sign change and found to full precision (TOMS 748).
//
// Two parameterisations: when S misses the axis (distance delta of its centre from the axis
// greater than its radius rho) the planes are indexed by psi in [-pi/2, pi/2], the plane at
// signed distance rho sin(psi) from S's centre, so the section radius is exactly rho cos(psi)
// and the contour is smooth through the end planes (tangent to S, where the two branches
// meet at the reflection of the tangent point). When S meets the axis every plane cuts it and
// phi in [0, 2 pi) is used; S's centre on the axis (the thesis's degenerate case, plane SEO
// undefined) needs no special treatment there: the contour is then a circle in space.
#pragma once

#include <string>
#include <vector>

#include "core/contour_types.hpp"
#include "reflect/mirror_point.hpp"
#include "scene/camera.hpp"
#include "scene/scene.hpp"

namespace catoptric {

// The interval of mirror-point angles of one half-plane that belong to the region.
struct HalfPlaneInterval {
  bool empty = true;
  double lo = 0, hi = 0;  // theta, 0 <= lo <= hi <= theta_rim
  bool lo_axis = false;   // lo is the axis (theta = 0), not a tangency
  bool hi_rim = false;    // hi is the rim (O's outline), not a tangency
};

class Level1Reflection {
 public:
  Level1Reflection(const Scene& scene, int reflected, int mirror);
  Level1Reflection(const Camera& camera, const Sphere& reflected, const Sphere& mirror);

  const Camera& camera() const { return camera_; }
  const Viewpoint& viewpoint() const { return eye_; }
  // Image of O's centre: every plane through the axis projects to a line through it.
  Vec2 axis_image() const;

  // ---- the region, evaluated directly (eye ray -> O -> mirror ray -> S) ----
  // Negative inside R(SO), positive outside, zero on its outline (tangency or O's outline);
  // world units. Continuous across O's outline where the region reaches it.
  double region_function(Vec2 p) const;
  bool inside(Vec2 p) const { return region_function(p) < 0; }
  // The outline point on the line p + s dir (unit dir) nearest to p, with |s| <= reach
  // (a bracket expanded from 1e-12 reach by factors of 4, then TOMS 748); false when none is
  // found.
  bool project_along(Vec2 p, Vec2 dir, double reach, Vec2& out) const;

  // ---- the rotating-plane machinery ----
  const Vec3& mirror_center() const { return c_; }
  double mirror_radius() const { return r_; }
  const Vec3& reflected_center() const { return s_center_; }
  double reflected_radius() const { return rho_; }
  const Vec3& axis_to_eye() const { return a_eye_; }  // unit, from O's centre towards the eye
  double axis_distance() const { return delta_; }     // of S's centre from the axis
  double phi_of_reflected_center() const { return phi_c_; }
  bool axis_meets_sphere() const { return delta_ <= rho_; }
  double theta_rim() const { return theta_rim_; }
  // Half-plane angle phi of the plane of psi (meaningful when !axis_meets_sphere()).
  double phi_of_psi(double psi) const;
  // Region interval in the half-plane at phi, and (case delta > rho) in the plane of psi.
  HalfPlaneInterval interval_at_phi(double phi) const;
  HalfPlaneInterval interval_at_psi(double psi) const;
  // Point of O at angle theta in half-plane phi, and its image.
  Vec3 mirror_point_at(double phi, double theta) const;
  Vec2 image_at(double phi, double theta) const {
    return camera_.project(mirror_point_at(phi, theta));
  }
  // Half-plane angle of the eye ray through image point p.
  double phi_of_image(Vec2 p) const;

 private:
  struct Section;  // S cut by one plane through the axis, in that plane's unit-sphere frame
  void init(const Sphere& reflected, const Sphere& mirror);
  Section section_at_phi(double phi) const;
  Section section_at_psi(double psi) const;
  HalfPlaneInterval solve(const Section& s) const;

 public:
  // Clearance of the rim half-line of half-plane phi from S (3-D, world units): < 0 iff the
  // ray grazing O there goes on to hit S.
  double rim_clearance(double phi) const;

 private:
  Camera camera_;
  Viewpoint eye_;
  Vec3 c_;          // O's centre
  double r_;        // O's radius
  Vec3 s_center_;   // S's centre
  double rho_;      // S's radius
  Vec3 a_eye_;      // unit axis direction from O's centre towards the eye
  Vec3 w1_, w2_;    // orthonormal, perpendicular to the axis; w1 x w2 = a_eye
  double inv_eye_;  // r / |eye - c| (0 for an orthographic eye)
  double theta_rim_;
  double s_c_;    // S's centre along the axis (from c)
  double delta_;  // S's centre's distance from the axis
  double phi_c_;  // half-plane angle of S's centre (0 when delta == 0)
};

struct Level1Options {
  double eps = 1e-4;       // Bezier tolerance, image-plane units
  double point_tol = 0.0;  // chord tolerance of the point sampling; 0 means eps
  bool fit_beziers = true;
};

struct Level1Loop {
  ContourComponent component;   // points ordered with the region on the left
  std::vector<size_t> corners;  // indices where the outline switches tangency <-> O's outline
  bool hole = false;            // the inner boundary of an annulus (clockwise)
};

// Which case of the analysis applied (docs/reflect-primitives.md).
enum class Level1Case {
  kClear,           // S misses the axis; the contour is one tangency loop inside R(O)
  kReachesOutline,  // S misses the axis; the loop runs along O's outline for a while
  kContainsAxis,    // S meets the reflected axis ray: one tangency loop around the axis image
  kInShadow,        // S meets the axis only behind O and stays in O's shadow: empty
  kCrescent,        // S straddles the shadow boundary: tangency piece + arc of O's outline
  kAnnulus,         // S covers the shadow all round: O's outline + an inner tangency loop
  kUnreachable,     // S misses the axis and is entirely in O's shadow: empty
};
const char* level1_case_name(Level1Case c);

struct Level1Result {
  std::vector<Level1Loop> loops;
  Level1Case configuration = Level1Case::kUnreachable;
  std::vector<std::string> diagnostics;
  size_t half_plane_solves = 0;
};

// The numerical algorithm: every boundary loop of R(SO), points refined to full precision,
// fitted with fit_cubic_chain (src/core/bezier_fit.hpp) within eps. An annulus (S behind
// O, larger than its shadow) gives two loops: O's outline and the inner tangency loop.
Level1Result level1_numerical(const Level1Reflection& geometry, const Level1Options& options);

// The interface shared with the general contour tracer (cross-checks): one ContourComponent
// per boundary loop, as above.
std::vector<ContourComponent> level1_contour_numerical(const Scene& scene, int reflected,
                                                       int mirror, double eps);

// The numerical algorithm's refinement, for other callers: the point of R(SO)'s outline in
// the same plane through the axis as p (in the image: on the line through axis_image() and
// p) nearest to p, solved by the rotating-plane machinery to full precision. Returns p
// unchanged when that plane holds no outline point (p beyond the ends of the reflection).
Vec2 refine_level1_contour_point(const Level1Reflection& geometry, Vec2 p);

// Nearest-point projection onto the outline for a loop already traced: the normal of the
// nearest segment of `points` (closed polyline) gives the direction, project_along the root.
// Returns p when no root is found within a few segment lengths.
Vec2 project_to_level1_outline(const Level1Reflection& geometry, const std::vector<Vec2>& points,
                               Vec2 p);

}  // namespace catoptric
