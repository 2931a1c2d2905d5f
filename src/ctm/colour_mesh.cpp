#include "ctm/colour_mesh.hpp"

#include <algorithm>
#include <cmath>

#include "ctm/forest_values.hpp"
#include "geometry/bezier.hpp"

namespace catoptric {
namespace {

Cubic to_cubic(const forest::Bezier& b) {
  return {{Vec2(b.p[0].x, b.p[0].y), Vec2(b.p[1].x, b.p[1].y), Vec2(b.p[2].x, b.p[2].y), Vec2(b.p[3].x, b.p[3].y)}};
}
forest::Bezier to_bezier(const Cubic& c) {
  return {{to_point(c.p[0]), to_point(c.p[1]), to_point(c.p[2]), to_point(c.p[3])}};
}
Cubic average(const Cubic& a, const Cubic& b) {
  Cubic m;
  for (int k = 0; k < 4; ++k) m.p[k] = 0.5 * (a.p[k] + b.p[k]);
  return m;
}

class Mesher {
 public:
  Mesher(const ColourSample& f, const MeshOptions& o, std::vector<forest::CoonsPatch>& out)
      : f_(f), o_(o), out_(out) {}

  // The ruled piece between bottom cubic B and top cubic T (both left to right).
  void piece(const Cubic& B, const Cubic& T, int du, int dv) {
    const Vec2 inner = 0.5 * (B.eval(0.5) + T.eval(0.5));
    auto P = [&](double u, double v) { return (1 - v) * B.eval(u) + v * T.eval(u); };
    const Rgb c0 = sample(B.p[0], inner), c1 = sample(B.p[3], inner), c2 = sample(T.p[3], inner),
              c3 = sample(T.p[0], inner);
    auto err = [&](double u, double v) {
      const Rgb want = sample(P(u, v), inner);
      const Rgb got = (1 - u) * (1 - v) * c0 + u * (1 - v) * c1 + u * v * c2 + (1 - u) * v * c3;
      const Rgb d = glm::abs(want - got);
      return std::max(d.x, std::max(d.y, d.z));
    };
    const double err_u = std::max(err(0.5, 0), err(0.5, 1));
    const double err_v = std::max(err(0, 0.5), err(1, 0.5));
    const double worst = std::max(err(0.5, 0.5), std::max(err_u, err_v));
    const double width = std::max(length(B.p[3] - B.p[0]), length(T.p[3] - T.p[0]));
    const double height = std::max(length(T.p[0] - B.p[0]), length(T.p[3] - B.p[3]));
    const bool can_u = du < o_.max_depth && width > o_.min_size;
    const bool can_v = dv < o_.max_depth && height > o_.min_size;
    if (worst > o_.colour_tol && (can_u || can_v)) {
      if (can_u && (err_u >= err_v || !can_v)) {
        Cubic bl, br, tl, tr;
        B.split(0.5, bl, br);
        T.split(0.5, tl, tr);
        piece(bl, tl, du + 1, dv);
        piece(br, tr, du + 1, dv);
      } else {
        const Cubic M = average(B, T);
        piece(B, M, du, dv + 1);
        piece(M, T, du, dv + 1);
      }
      return;
    }
    forest::CoonsPatch cp;
    Cubic top_reversed{{T.p[3], T.p[2], T.p[1], T.p[0]}};
    cp.edges[0] = to_bezier(B);
    cp.edges[1] = straight_cubic(B.p[3], T.p[3]);
    cp.edges[2] = to_bezier(top_reversed);
    cp.edges[3] = straight_cubic(T.p[0], B.p[0]);
    cp.corners[0] = to_colour(c0);
    cp.corners[1] = to_colour(c1);
    cp.corners[2] = to_colour(c2);
    cp.corners[3] = to_colour(c3);
    out_.push_back(cp);
  }

 private:
  // Samples the colour, falling back to a point nudged towards `inner` where the chain misses
  // (a corner within the geometric tolerance outside the true region).
  Rgb sample(Vec2 p, Vec2 inner) const {
    Rgb c;
    for (int k = 0; k < 8; ++k) {
      if (f_(p, c)) return c;
      p = 0.5 * (p + inner);
    }
    return f_(inner, c) ? c : Rgb(0.0);
  }

  const ColourSample& f_;
  const MeshOptions& o_;
  std::vector<forest::CoonsPatch>& out_;
};

}  // namespace

void colour_mesh(const std::vector<forest::Trapezoid>& traps, const ColourSample& colour,
                 const MeshOptions& options, std::vector<forest::CoonsPatch>& out) {
  Mesher m(colour, options, out);
  for (const forest::Trapezoid& t : traps) {
    if (t.bottom.empty() || t.top.empty() || !(t.x1 > t.x0)) continue;
    std::vector<double> xs{t.x0, t.x1};
    for (const forest::Bezier& b : t.bottom) xs.push_back(b.p[3].x);
    for (const forest::Bezier& b : t.top) xs.push_back(b.p[3].x);
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    const std::vector<std::vector<forest::Bezier>> sides{t.bottom, t.top};
    for (size_t i = 0; i + 1 < xs.size(); ++i) {
      const double xa = std::max(xs[i], t.x0), xb = std::min(xs[i + 1], t.x1);
      if (!(xb > xa)) continue;
      const auto b = forest::restrict_to_slab(sides, {{0, false}}, xa, xb);
      const auto u = forest::restrict_to_slab(sides, {{1, false}}, xa, xb);
      if (b.size() != 1 || u.size() != 1) continue;  // a zero-width sliver between joints
      m.piece(to_cubic(b[0]), to_cubic(u[0]), 0, 0);
    }
  }
}

}  // namespace catoptric
