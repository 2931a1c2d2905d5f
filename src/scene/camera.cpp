#include "scene/camera.hpp"

#include <cmath>

namespace catoptric {

Camera::Camera(const Scene& scene) : projection_(scene.camera.projection), eye_(scene.camera.eye) {
  f_ = normalize(scene.camera.look_at - scene.camera.eye);
  r_ = normalize(cross(f_, scene.camera.up));
  u_ = cross(r_, f_);
  const double pi = std::acos(-1.0);
  h_ = projection_ == Projection::kPerspective ? std::tan(scene.camera.fov_deg * pi / 360.0)
                                               : scene.camera.height / 2.0;
  w_ = h_ * scene.width / scene.height;
}

Vec2 Camera::project(const Vec3& p) const {
  const Vec3 v = p - eye_;
  if (projection_ == Projection::kPerspective) {
    const double z = dot(v, f_);
    return {dot(v, r_) / z, dot(v, u_) / z};
  }
  return {dot(v, r_), dot(v, u_)};
}

}  // namespace catoptric
