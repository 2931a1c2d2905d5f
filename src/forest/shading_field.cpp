#include "forest/shading_field.hpp"

#include <algorithm>
#include <cmath>

namespace catoptric::forest {

namespace {

struct V3 {
  double x, y, z;
};
V3 operator+(V3 a, V3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
V3 operator-(V3 a, V3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
V3 operator*(double k, V3 a) {
  return {k * a.x, k * a.y, k * a.z};
}
double dot(V3 a, V3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
V3 unit(V3 a) {
  return (1 / std::sqrt(dot(a, a))) * a;
}
V3 v3(const double* p) {
  return {p[0], p[1], p[2]};
}

// The spec's phong term at a hit with outward normal n and mirror direction m.
Colour surface_term(const SceneShading& sh, const ShadingSphere& s, V3 n, V3 m) {
  Colour c{sh.ambient * s.colour.r, sh.ambient * s.colour.g, sh.ambient * s.colour.b};
  for (const ShadingLight& l : sh.lights) {
    const V3 d = v3(l.direction);
    const double nl = std::max(0.0, dot(n, d)), rl = std::max(0.0, dot(m, d));
    const double spec = s.specular * std::pow(rl, s.shininess);
    c.r += (s.diffuse * nl * s.colour.r + spec) * l.colour.r;
    c.g += (s.diffuse * nl * s.colour.g + spec) * l.colour.g;
    c.b += (s.diffuse * nl * s.colour.b + spec) * l.colour.b;
  }
  return c;
}

}  // namespace

Colour shading_field(const Forest& f, uint32_t node, double x, double y) {
  const SceneShading& sh = *f.shading;
  const CameraFrame& cam = f.camera;
  const V3 fw = v3(cam.forward), rt = v3(cam.right), up = v3(cam.up);
  V3 o = v3(cam.eye), d = fw;
  if (cam.projection == Projection::kPerspective)
    d = unit(fw + x * rt + y * up);
  else
    o = o + x * rt + y * up;
  const std::vector<uint32_t>& string = f.nodes.at(node).string;
  Colour total;
  double weight = 1;
  for (size_t k = string.size(); k-- > 0;) {
    const ShadingSphere& s = sh.spheres.at(string[k]);
    const V3 oc = v3(s.centre) - o;
    const double b = dot(oc, d);  // distance to the foot of the perpendicular
    const V3 perp = oc - b * d;
    const double disc = s.radius * s.radius - dot(perp, perp),
                 c = dot(oc, oc) - s.radius * s.radius;
    // The near root without cancellation (as the CTM's chain shading); a miss: the closest point.
    const double t = disc >= 0 ? c / (b + std::sqrt(disc)) : b;
    const V3 p = o + t * d;
    const V3 n = unit(p - v3(s.centre));
    const V3 m = unit(d - 2 * dot(d, n) * n);
    const Colour term = surface_term(sh, s, n, m);
    total.r += weight * term.r, total.g += weight * term.g, total.b += weight * term.b;
    if (k > 0) weight *= s.reflectance;
    o = p, d = m;
  }
  if (string.size() - 1 < f.max_depth) {
    const double k = weight * sh.spheres.at(string[0]).reflectance;
    total.r += k * f.background.r, total.g += k * f.background.g, total.b += k * f.background.b;
  }
  return total;
}

}  // namespace catoptric::forest
