#include "contour/reflection_field.hpp"

#include <algorithm>
#include <cmath>

#include "core/dual.hpp"
#include "core/error.hpp"

namespace catoptric {

std::vector<int> parse_reflection_string(const Scene& scene, const std::string& text) {
  auto fail = [&](const std::string& why) { throw InputError("string \"" + text + "\": " + why); };
  bool single = true;
  for (const Sphere& s : scene.spheres) single = single && s.name.size() == 1;
  std::vector<std::string> names;
  if (text.empty()) fail("empty reflection string");
  if (single && text.find('.') == std::string::npos) {
    for (char c : text) names.emplace_back(1, c);
  } else {
    size_t start = 0;
    for (;;) {
      const size_t dot = text.find('.', start);
      names.push_back(
          text.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
  }
  std::vector<int> out;
  for (const std::string& n : names) {
    if (n.empty()) fail("empty sphere name (names are dot-separated: Mol12.Mol3)");
    const int i = scene.find_sphere(n);
    if (i < 0) fail("no sphere named \"" + n + "\" in the scene");
    if (!out.empty() && out.back() == i)
      fail("sphere \"" + n + "\" twice in a row (a sphere cannot reflect itself)");
    out.push_back(i);
  }
  if (out.size() > 17) fail("level " + std::to_string(out.size() - 1) + " is above the limit 16");
  return out;
}

std::string format_reflection_string(const Scene& scene, const std::vector<int>& spheres) {
  bool single = true;
  for (const Sphere& s : scene.spheres) single = single && s.name.size() == 1;
  std::string out;
  for (size_t i = 0; i < spheres.size(); ++i) {
    if (!single && i > 0) out += '.';
    out += scene.spheres[spheres[i]].name;
  }
  return out;
}

Box2 projected_sphere_box(const Camera& cam, const Sphere& s, bool& bounded) {
  const Vec3 v = s.center - cam.eye();
  const double cx = dot(v, cam.right()), cy = dot(v, cam.up()), cz = dot(v, cam.forward());
  const double r = s.radius;
  bounded = true;
  if (cam.projection() == Projection::kOrthographic) return {{cx - r, cy - r}, {cx + r, cy + r}};
  const double a = cz * cz - r * r;
  if (!(cz > r) || !(a > 1e-12 * cz * cz)) {
    bounded = false;
    const Vec2 h(4 * cam.half_width(), 4 * cam.half_height());
    return {-h, h};
  }
  // Extreme x = X/Z over the sphere: planes x Z - X = 0 tangent to it,
  // (x cz - cx)^2 = r^2 (1 + x^2)  =>  a x^2 - 2 cx cz x + cx^2 - r^2 = 0 (same for y).
  auto extent = [&](double c, double& lo, double& hi) {
    const double disc = std::sqrt(std::max(0.0, c * c * cz * cz - a * (c * c - r * r)));
    lo = (c * cz - disc) / a;
    hi = (c * cz + disc) / a;
  };
  Box2 b;
  extent(cx, b.lo.x, b.hi.x);
  extent(cy, b.lo.y, b.hi.y);
  return b;
}

namespace {
Box2 default_window(const Scene& scene, const std::vector<int>& string) {
  const Camera cam(scene);
  bool bounded = true;
  Box2 b = projected_sphere_box(cam, scene.spheres[string.back()], bounded);
  const Vec2 c = b.center(), h = b.half() * 1.01;
  return {c - h, c + h};
}
}  // namespace

ReflectionField::ReflectionField(const Scene& scene, std::vector<int> string, Box2 window)
    : scene_(scene), camera_(scene_), string_(std::move(string)), window_(window) {
  hit_order_.assign(string_.rbegin(), string_.rend());
}

ReflectionField::ReflectionField(const Scene& scene, std::vector<int> string)
    : ReflectionField(scene, string, default_window(scene, string)) {}

double ReflectionField::scale() const {
  return std::max(window_.half().y, window_.half().x);
}

// Evaluates stages 0..upto, stopping after the first stage that is >= 0. Returns the index of
// that stage, or -1 when all evaluated stages are negative.
template <class T>
int ReflectionField::run(const T& x, const T& y, int upto, T* values) const {
  using V = V3<T>;
  auto lift = [](const Vec3& v) { return V{T(v.x), T(v.y), T(v.z)}; };
  // Stage 0: the window.
  {
    const T ax = x - T(window_.center().x), ay = y - T(window_.center().y);
    const T wx = (value_of(ax) < 0 ? -ax : ax) - T(window_.half().x);
    const T wy = (value_of(ay) < 0 ? -ay : ay) - T(window_.half().y);
    values[0] = value_of(wx) > value_of(wy) ? wx : wy;
    if (value_of(values[0]) >= 0) return 0;
    if (upto == 0) return -1;
  }
  V o, d;
  const V f = lift(camera_.forward()), r = lift(camera_.right()), u = lift(camera_.up());
  if (camera_.projection() == Projection::kPerspective) {
    o = lift(camera_.eye());
    const V dd = f + x * r + y * u;
    d = (T(1.0) / sqrt(dot3(dd, dd))) * dd;
  } else {
    o = lift(camera_.eye()) + x * r + y * u;
    d = f;
  }
  for (int k = 1; k <= upto && k <= int(hit_order_.size()); ++k) {
    const Sphere& s = scene_.spheres[hit_order_[k - 1]];
    const V c = lift(s.center);
    const T R(s.radius);
    const V oc = c - o;
    const T b = dot3(oc, d);
    const V perp = oc - b * d;
    const T p2 = dot3(perp, perp);
    const T oc2 = dot3(oc, oc);
    // Distance from the centre to the half-line, minus the radius.
    T v = value_of(b) > 0 ? sqrt(p2) - R : sqrt(oc2) - R;
    // A ray starting inside the sphere does not see it (only an orthographic eye plane can
    // cut a sphere): there the stage is positive, R - |oc|.
    if (value_of(oc2) <= s.radius * s.radius) v = R - sqrt(oc2);
    values[k] = v;
    if (value_of(v) >= 0) return k;
    if (k == upto || k == int(hit_order_.size())) break;
    // Hit point and mirror ray (ray.hpp's cancellation-free near root).
    const T t = (oc2 - R * R) / (b + sqrt(R * R - p2));
    const V p = o + t * d;
    const V n = (T(1.0) / R) * (p - c);
    const V m = d - (T(2.0) * dot3(d, n)) * n;
    d = (T(1.0) / sqrt(dot3(m, m))) * m;
    o = p;
  }
  return -1;
}

int ReflectionField::first_failing(Vec2 p, double* value) const {
  double vals[20];
  const int f = run<double>(p.x, p.y, child_stage(), vals);
  if (value) *value = vals[f < 0 ? child_stage() : f];
  return f;
}

bool ReflectionField::in_parent(Vec2 p) const {
  double vals[20];
  return run<double>(p.x, p.y, child_stage() - 1, vals) < 0;
}

bool ReflectionField::stage(int k, Vec2 p, double& value, Vec2& grad) const {
  Dual2 vals[20];
  const int f = run<Dual2>(Dual2(p.x, 1, 0), Dual2(p.y, 0, 1), k, vals);
  if (f >= 0 && f < k) return false;
  value = vals[k].v;
  grad = {vals[k].dx, vals[k].dy};
  return true;
}

int ReflectionField::stages(Vec2 p, double* values, Vec2* grads) const {
  Dual2 vals[20];
  const int f = run<Dual2>(Dual2(p.x, 1, 0), Dual2(p.y, 0, 1), child_stage(), vals);
  const int count = f < 0 ? stage_count() : f + 1;
  for (int k = 0; k < count; ++k) {
    values[k] = vals[k].v;
    grads[k] = {vals[k].dx, vals[k].dy};
  }
  return count;
}

bool ReflectionField::project_to_stage(int k, Vec2& p, double tol) const {
  Vec2 q = p;
  for (int it = 0; it < 40; ++it) {
    double v;
    Vec2 gr;
    if (!stage(k, q, v, gr)) return false;
    const double g2 = dot(gr, gr);
    if (!(g2 > 0.0) || !std::isfinite(g2)) return false;
    const Vec2 step = (v / g2) * gr;
    // Guard against wild steps where the gradient nearly vanishes.
    if (length(step) > 0.25 * scale()) return false;
    q -= step;
    if (length(step) <= tol) {
      p = q;
      return true;
    }
  }
  return false;
}

}  // namespace catoptric
