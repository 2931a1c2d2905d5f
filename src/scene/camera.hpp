// The spec's camera: image-plane basis, pixel centres and eye rays.
#pragma once

#include "core/ray.hpp"
#include "scene/scene.hpp"

namespace catoptric {

// Image-plane coordinates: x in [-w, w] rightwards, y in [-h, h] upwards.
class Camera {
 public:
  explicit Camera(const Scene& scene);

  Projection projection() const { return projection_; }
  double half_width() const { return w_; }   // w
  double half_height() const { return h_; }  // h
  const Vec3& eye() const { return eye_; }
  const Vec3& forward() const { return f_; }
  const Vec3& right() const { return r_; }
  const Vec3& up() const { return u_; }

  // The eye ray through image-plane point (x, y).
  Ray eye_ray(double x, double y) const {
    if (projection_ == Projection::kPerspective) return {eye_, normalize(f_ + x * r_ + y * u_)};
    return {eye_ + x * r_ + y * u_, f_};
  }

  // Inverse of eye_ray for points in front of the eye: the image-plane point whose eye ray
  // passes through p (perspective: central projection; orthographic: parallel projection).
  Vec2 project(const Vec3& p) const;

 private:
  Projection projection_;
  Vec3 eye_, f_, r_, u_;
  double w_, h_;
};

// Pixel grid of a W x H raster over the image plane (the spec's pixel centres).
struct PixelGrid {
  int width, height;
  double w, h;  // image-plane half extents

  PixelGrid(int width_px, int height_px, double half_w, double half_h)
      : width(width_px), height(height_px), w(half_w), h(half_h) {}

  double pixel_size() const { return 2.0 * h / height; }  // side of a pixel's square
  // A pixel's width and height (they differ a little at a size not of the image's aspect).
  Vec2 pixel_extent() const { return {2.0 * w / width, 2.0 * h / height}; }
  Vec2 corner() const { return {-w, -h}; }  // the image's lower left corner
  // Centre of column i, row j (j from the top).
  double x_at(double i) const { return (2.0 * (i + 0.5) / width - 1.0) * w; }
  double y_at(double j) const { return (1.0 - 2.0 * (j + 0.5) / height) * h; }
  // Continuous pixel coordinates of an image-plane point (pixel i covers [i, i+1)).
  double col_of(double x) const { return (x / w + 1.0) * 0.5 * width; }
  double row_of(double y) const { return (1.0 - y / h) * 0.5 * height; }
};

}  // namespace catoptric
