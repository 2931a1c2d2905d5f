#include "oracle/oracle_trace.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <stdexcept>

namespace catoptric::oracle {

using glm::cross;
using glm::dot;
using glm::normalize;

Basis camera_basis(const OScene& s) {
  Basis b;
  b.f = normalize(s.camera.look_at - s.camera.eye);
  b.r = normalize(cross(b.f, s.camera.up));
  b.u = cross(b.r, b.f);
  const double pi = std::acos(-1.0);
  b.h = s.camera.orthographic ? s.camera.height / 2 : std::tan(s.camera.fov_deg * pi / 360);
  b.w = b.h * s.width / s.height;
  return b;
}

double front_hit(const ORay& ray, const V3& center, double radius) {
  // |o + t d - c|^2 = r^2 with |d| = 1: t = b -+ sqrt(r^2 - p^2), b the distance to the foot
  // of the perpendicular from c, p its length (computed directly, not as |oc|^2 - b^2, which
  // loses the digits of a grazing or far ray).
  const V3 oc = center - ray.origin;
  const double b = dot(oc, ray.dir);
  const bool outside = dot(oc, oc) > radius * radius;
  if (!outside || b <= 0) return kMiss;  // inside, or the sphere is behind the origin
  const V3 foot = oc - b * ray.dir;
  const double half_chord2 = radius * radius - dot(foot, foot);
  if (half_chord2 < 0) return kMiss;
  return b - std::sqrt(half_chord2);
}

V3 mirror(const V3& d, const V3& n) {
  return d - 2 * dot(d, n) * n;
}

Tracer::Tracer(OScene scene) : scene_(std::move(scene)), basis_(camera_basis(scene_)) {
  for (const OLight& l : scene_.lights) light_dirs_.push_back(normalize(l.direction));
}

ORay Tracer::eye_ray(double x, double y) const {
  const Basis& b = basis_;
  if (scene_.camera.orthographic) return {scene_.camera.eye + x * b.r + y * b.u, b.f};
  return {scene_.camera.eye, normalize(b.f + x * b.r + y * b.u)};
}

int Tracer::nearest(const ORay& ray, int skip, double& t) const {
  int best = -1;
  t = kMiss;
  for (int i = 0; i < int(scene_.spheres.size()); ++i) {
    if (i == skip) continue;
    const double ti = front_hit(ray, scene_.spheres[i].center, scene_.spheres[i].radius);
    if (ti < t) t = ti, best = i;
  }
  return best;
}

V3 Tracer::surface(const OSphere& s, const V3& n, const V3& mirror_dir) const {
  if (!scene_.phong) return s.color;
  V3 c = scene_.ambient * s.color;
  for (size_t k = 0; k < light_dirs_.size(); ++k) {
    const V3& l = light_dirs_[k];
    const double diffuse = s.diffuse * std::max(0.0, dot(n, l));
    const double specular = s.specular * std::pow(std::max(0.0, dot(mirror_dir, l)), s.shininess);
    c += (diffuse * s.color + V3(specular)) * scene_.lights[k].color;
  }
  return c;
}

// A ray at `level` (0: the eye ray) that may not see sphere `skip` (the mirror it leaves).
V3 Tracer::trace(const ORay& ray, int level, int skip) const {
  double t;
  const int i = nearest(ray, skip, t);
  if (i < 0) return scene_.background;
  const OSphere& s = scene_.spheres[i];
  const V3 hit = ray.origin + t * ray.dir;
  const V3 n = (hit - s.center) / s.radius;
  const V3 m = normalize(mirror(ray.dir, n));
  const V3 own = surface(s, n, m);
  if (level >= scene_.max_depth) return own;
  return own + s.reflectance * trace({hit, m}, level + 1, i);
}

V3 Tracer::colour_at(double x, double y) const {
  return trace(eye_ray(x, y), 0, -1);
}

bool Tracer::forced_chain(const std::vector<int>& str, double x, double y) const {
  ORay ray = eye_ray(x, y);
  for (int k = int(str.size()) - 1; k >= 0; --k) {
    const OSphere& s = scene_.spheres[size_t(str[size_t(k)])];
    const double t = front_hit(ray, s.center, s.radius);
    if (t == kMiss) return false;
    const V3 hit = ray.origin + t * ray.dir;
    ray = {hit, normalize(mirror(ray.dir, (hit - s.center) / s.radius))};
  }
  return true;
}

std::vector<double> render(const Tracer& tracer, int width, int height, int n) {
  const Basis& b = tracer.basis();
  const double side = 2 * b.h / height;  // the spec's pixel square
  std::vector<double> out(size_t(width) * height * 3);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      const double cx = (2 * (i + 0.5) / width - 1) * b.w, cy = (1 - 2 * (j + 0.5) / height) * b.h;
      V3 sum(0.0);
      for (int sj = 0; sj < n; ++sj)
        for (int si = 0; si < n; ++si)
          sum += tracer.colour_at(cx + ((si + 0.5) / n - 0.5) * side,
                                  cy - ((sj + 0.5) / n - 0.5) * side);
      const V3 mean = sum / double(n * n);
      double* px = &out[(size_t(j) * width + i) * 3];
      px[0] = mean.x, px[1] = mean.y, px[2] = mean.z;
    }
  return out;
}

BarCheck bar_check(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size() || a.empty() || a.size() % 3)
    throw std::invalid_argument("bar_check: sizes");
  BarCheck c;
  double sum = 0;
  size_t within = 0;
  for (size_t p = 0; p < a.size(); p += 3) {
    double worst = 0;
    for (size_t k = p; k < p + 3; ++k) {
      const double d = std::abs(std::clamp(a[k], 0.0, 1.0) - std::clamp(b[k], 0.0, 1.0));
      sum += d;
      worst = std::max(worst, d);
    }
    within += worst <= 4.0 / 255;
    c.max = std::max(c.max, worst);
  }
  c.mean = sum / double(a.size());
  c.within_4 = double(within) / double(a.size() / 3);
  return c;
}

}  // namespace catoptric::oracle
