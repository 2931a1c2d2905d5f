#include "oracle/oracle_random.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <random>

namespace catoptric::oracle {

namespace {

struct Dice {
  std::mt19937_64 rng;
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }
  V3 colour(double lo, double hi) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }
  V3 unit() {
    std::normal_distribution<double> n;
    for (;;) {
      const V3 v(n(rng), n(rng), n(rng));
      if (glm::length(v) > 1e-3) return glm::normalize(v);
    }
  }
};

void add_spheres(Dice& d, OScene& s, int count, double side) {
  for (int tries = 0; int(s.spheres.size()) < count && tries < 100000; ++tries) {
    OSphere sp;
    sp.radius = d.uniform(0.3, 1.1);
    sp.center = {d.uniform(-0.5, 0.5) * side, d.uniform(-0.5, 0.5) * side,
                 d.uniform(-0.5, 0.5) * side};
    bool apart = true;
    for (const OSphere& o : s.spheres)
      apart = apart && glm::length(o.center - sp.center) > 1.03 * (o.radius + sp.radius);
    if (!apart) continue;
    sp.name = std::string(1, char('A' + s.spheres.size()));
    sp.color = d.colour(0.05, 0.8);
    sp.reflectance = d.integer(0, 5) == 0 ? 0.0 : d.uniform(0.2, 0.9);
    if (s.phong) {
      sp.diffuse = d.uniform(0.3, 1.0);
      sp.specular = d.uniform(0.0, 0.8);
      sp.shininess = d.uniform(5, 60);
    }
    s.spheres.push_back(sp);
  }
}

// Whether every sphere lies wholly beyond the plane through `eye` normal to f (for an
// orthographic camera: in front of the image plane) and outside a ball of `clear` around it.
bool clear_of(const OScene& s, const V3& eye, const V3& f, double clear) {
  for (const OSphere& sp : s.spheres)
    if (glm::dot(sp.center - eye, f) <= sp.radius ||
        glm::length(sp.center - eye) <= sp.radius + clear)
      return false;
  return true;
}

OScene draw_scene(Dice& d, bool orthographic) {
  OScene s;
  const int shapes[][2] = {{128, 96}, {96, 128}, {128, 128}};
  const int shape = d.integer(0, 2);
  s.width = shapes[shape][0], s.height = shapes[shape][1];
  s.max_depth = d.integer(1, 4);
  s.background = d.colour(0, 0.2);
  s.phong = d.integer(0, 2) == 0;
  if (s.phong) {
    s.ambient = d.uniform(0.05, 0.3);
    for (int k = d.integer(1, 2); k > 0; --k) s.lights.push_back({d.unit(), d.colour(0.3, 1.0)});
  }
  const int count = d.integer(2, 12);
  const double side = 2.2 * std::cbrt(double(count));
  add_spheres(d, s, count, side);
  // The camera: on a random direction from the middle, looking near the middle, with `up` a
  // random direction at least ~37 degrees off the view axis (roll and tilt).
  for (;;) {
    const V3 dir = d.unit();
    const V3 look_at = side * 0.15 * V3(d.uniform(-1, 1), d.uniform(-1, 1), d.uniform(-1, 1));
    const V3 eye = look_at + dir * (side * d.uniform(1.3, 1.9));
    V3 up = d.unit();
    if (std::abs(glm::dot(up, dir)) > 0.8) continue;
    if (!clear_of(s, eye, -dir, 0.05 * side)) continue;
    s.camera.eye = eye;
    s.camera.look_at = look_at;
    s.camera.up = up * d.uniform(0.5, 2.0);  // not of unit length either
    break;
  }
  s.camera.orthographic = orthographic;
  if (orthographic)
    s.camera.height = side * d.uniform(0.8, 1.2);
  else
    s.camera.fov_deg = d.uniform(35, 60);
  return s;
}

}  // namespace

Content content(const Tracer& t, int w, int h) {
  Content c;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      const double x = (2 * (i + 0.5) / w - 1) * t.basis().w,
                   y = (1 - 2 * (j + 0.5) / h) * t.basis().h;
      const ORay eye = t.eye_ray(x, y);
      double d;
      const int k = t.nearest(eye, -1, d);
      if (k < 0) continue;
      c.spheres += 1.0 / (w * h);
      const OSphere& s = t.scene().spheres[size_t(k)];
      const V3 hit = eye.origin + d * eye.dir;
      const ORay m{hit, glm::normalize(mirror(eye.dir, (hit - s.center) / s.radius))};
      if (t.nearest(m, k, d) >= 0) c.reflections += 1.0 / (w * h);
    }
  return c;
}

OScene random_scene(uint64_t seed, bool orthographic) {
  Dice d{std::mt19937_64(seed)};
  for (;;) {
    OScene s = draw_scene(d, orthographic);
    const Content c = content(Tracer(s), s.width, s.height);
    if (c.spheres >= 0.15 && c.reflections >= 0.01) return s;
  }
}

}  // namespace catoptric::oracle
