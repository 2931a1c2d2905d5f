#include "pdf/ps_field.hpp"

#include "pdf/ps_stack.hpp"

namespace catoptric::drivers {

namespace {

struct V3 {
  PsExpr x, y, z;
};
V3 v3(const double* p) {
  return {ps_num(p[0]), ps_num(p[1]), ps_num(p[2])};
}
V3 operator+(const V3& a, const V3& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
V3 operator-(const V3& a, const V3& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
V3 operator*(const PsExpr& k, const V3& a) {
  return {k * a.x, k * a.y, k * a.z};
}
PsExpr dot(const V3& a, const V3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
V3 keep(PsStack& s, const V3& a) {
  const PsExpr x = s.keep(a.x), y = s.keep(a.y);
  return {x, y, s.keep(a.z)};
}
// a / |a|, on the stack.
V3 unit(PsStack& s, const V3& a) {
  const V3 k = keep(s, a);
  const PsExpr len = s.keep(ps_sqrt(dot(k, k)));
  return keep(s, {k.x / len, k.y / len, k.z / len});
}
void live(std::vector<PsExpr>& out, const V3& a) {
  out.insert(out.end(), {a.x, a.y, a.z});
}

class FieldProgram {
 public:
  FieldProgram(const forest::Forest& f, uint32_t node)
      : f_(f), sh_(*f.shading), node_(node), s_(2) {}

  void build() {
    ray();
    const std::vector<uint32_t>& string = f_.nodes.at(node_).string;
    double weight = 1;
    for (size_t k = string.size(); k-- > 0;) {
      const forest::ShadingSphere& sphere = sh_.spheres.at(string[k]);
      bounce(sphere, weight);
      if (k > 0) weight *= sphere.reflectance;
    }
    if (string.size() - 1 < f_.max_depth) {
      const double k = weight * sh_.spheres.at(string[0]).reflectance;
      acc_[0] = acc_[0] + ps_num(k * f_.background.r);
      acc_[1] = acc_[1] + ps_num(k * f_.background.g);
      acc_[2] = acc_[2] + ps_num(k * f_.background.b);
    }
    s_.finish({acc_[0], acc_[1], acc_[2]});
  }
  const PsStack& stack() const { return s_; }

 private:
  // The eye ray through the input point (x, y).
  void ray() {
    const forest::CameraFrame& c = f_.camera;
    const PsExpr x = s_.input(0), y = s_.input(1);
    const V3 across = x * v3(c.right) + y * v3(c.up);
    if (c.projection == forest::Projection::kPerspective) {
      o_ = v3(c.eye);
      d_ = unit(s_, v3(c.forward) + across);
    } else {
      o_ = keep(s_, v3(c.eye) + across);
      d_ = v3(c.forward);
    }
    retain({});
  }

  // One sphere of the chain: hit, normal, mirror direction, its phong term into the sums.
  void bounce(const forest::ShadingSphere& sphere, double weight) {
    const V3 centre = v3(sphere.centre);
    const PsExpr r2 = ps_num(sphere.radius * sphere.radius);
    const V3 oc = keep(s_, centre - o_);
    const PsExpr b = s_.keep(dot(oc, d_));  // distance to the foot of the perpendicular
    const V3 perp = keep(s_, oc - b * d_);
    const PsExpr disc = s_.keep(r2 - dot(perp, perp)), c = s_.keep(dot(oc, oc) - r2);
    const PsExpr t = s_.keep(ps_near_root(disc, b, c));
    const V3 p = keep(s_, o_ + t * d_);
    retain({p.x, p.y, p.z});
    const V3 n = unit(s_, p - centre);
    retain({p.x, p.y, p.z, n.x, n.y, n.z});
    const PsExpr dn = s_.keep(dot(d_, n));
    const V3 m = unit(s_, d_ - (ps_num(2) * dn) * n);
    retain({p.x, p.y, p.z, n.x, n.y, n.z, m.x, m.y, m.z});
    const forest::Colour& col = sphere.colour;
    const double base[3] = {col.r, col.g, col.b};
    PsExpr term[3];
    for (int ch = 0; ch < 3; ++ch) term[ch] = ps_num(weight * sh_.ambient * base[ch]);
    std::vector<PsExpr> lights;
    for (const forest::ShadingLight& l : sh_.lights) {
      const V3 dir = v3(l.direction);
      const PsExpr nl = s_.keep(ps_max0(dot(n, dir)));
      const PsExpr sp = s_.keep(ps_pow(ps_max0(dot(m, dir)), sphere.shininess));
      lights.insert(lights.end(), {nl, sp});
      const double lc[3] = {l.colour.r, l.colour.g, l.colour.b};
      for (int ch = 0; ch < 3; ++ch)
        term[ch] = term[ch] + ps_num(weight * sphere.diffuse * base[ch] * lc[ch]) * nl +
                   ps_num(weight * sphere.specular * lc[ch]) * sp;
    }
    for (int ch = 0; ch < 3; ++ch) acc_[ch] = s_.keep(acc_[ch] + term[ch]);
    o_ = p, d_ = m;
    retain({});
  }

  // Drops every slot but the ray, the sums and `also`.
  void retain(std::vector<PsExpr> also) {
    live(also, o_), live(also, d_);
    also.insert(also.end(), {acc_[0], acc_[1], acc_[2]});
    s_.retain(also);
  }

  const forest::Forest& f_;
  const forest::SceneShading& sh_;
  uint32_t node_;
  PsStack s_;
  V3 o_, d_;
  PsExpr acc_[3] = {ps_num(0), ps_num(0), ps_num(0)};
};

}  // namespace

std::string ps_field_program(const forest::Forest& f, uint32_t node) {
  FieldProgram p(f, node);
  p.build();
  return "{ " + p.stack().code() + " }";
}

size_t ps_field_stack_depth(const forest::Forest& f, uint32_t node) {
  FieldProgram p(f, node);
  p.build();
  return p.stack().max_depth();
}

}  // namespace catoptric::drivers
