#include "ctm/colour_mesh.hpp"

#include <algorithm>
#include <cmath>

#include "ctm/forest_values.hpp"

namespace catoptric {
namespace {

class Mesher {
 public:
  Mesher(const ColourSample& f, const MeshOptions& o, std::vector<forest::CoonsPatch>& out) : f_(f), o_(o), out_(out) {}

  // A straight column between bottom line (xa, ba)-(xb, bb) and top line (xa, ta)-(xb, tb).
  void column(double xa, double xb, double ba, double bb, double ta, double tb) {
    const Vec2 c((xa + xb) / 2, (ba + bb + ta + tb) / 4);
    piece(xa, xb, ba, bb, ta, tb, 0, 1, c, 0, 0);
  }

 private:
  Vec2 at(double xa, double xb, double ba, double bb, double ta, double tb, double u, double v) const {
    const double x = xa + u * (xb - xa);
    const double yb = ba + u * (bb - ba), yt = ta + u * (tb - ta);
    return {x, yb + v * (yt - yb)};
  }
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
  void piece(double xa, double xb, double ba, double bb, double ta, double tb, double v0, double v1, Vec2 inner,
             int du, int dv) {
    auto P = [&](double u, double v) { return at(xa, xb, ba, bb, ta, tb, u, v); };
    const Vec2 p0 = P(0, v0), p1 = P(1, v0), p2 = P(1, v1), p3 = P(0, v1);
    const Rgb c0 = sample(p0, inner), c1 = sample(p1, inner), c2 = sample(p2, inner), c3 = sample(p3, inner);
    // Bilinear prediction against exact samples at the centre and the edge midpoints.
    double err_u = 0, err_v = 0;
    const double vm = 0.5 * (v0 + v1);
    auto err = [&](double u, double v, double s, double t) {
      const Rgb want = sample(P(u, v), inner);
      const Rgb got = (1 - s) * (1 - t) * c0 + s * (1 - t) * c1 + s * t * c2 + (1 - s) * t * c3;
      const Rgb d = glm::abs(want - got);
      return std::max(d.x, std::max(d.y, d.z));
    };
    err_u = std::max(err(0.5, v0, 0.5, 0), err(0.5, v1, 0.5, 1));
    err_v = std::max(err(0, vm, 0, 0.5), err(1, vm, 1, 0.5));
    const double centre = err(0.5, vm, 0.5, 0.5);
    const double width = xb - xa;
    const double height = std::max(std::fabs(P(0, v1).y - P(0, v0).y), std::fabs(P(1, v1).y - P(1, v0).y));
    const bool can_u = du < o_.max_depth && width > o_.min_size;
    const bool can_v = dv < o_.max_depth && height > o_.min_size;
    const double worst = std::max(centre, std::max(err_u, err_v));
    if (worst > o_.colour_tol && (can_u || can_v)) {
      if (can_u && (err_u >= err_v || !can_v)) {
        const double xm = 0.5 * (xa + xb), bm = 0.5 * (ba + bb), tm = 0.5 * (ta + tb);
        piece(xa, xm, ba, bm, ta, tm, v0, v1, inner, du + 1, dv);
        piece(xm, xb, bm, bb, tm, tb, v0, v1, inner, du + 1, dv);
      } else {
        piece(xa, xb, ba, bb, ta, tb, v0, vm, inner, du, dv + 1);
        piece(xa, xb, ba, bb, ta, tb, vm, v1, inner, du, dv + 1);
      }
      return;
    }
    forest::CoonsPatch cp;
    cp.edges[0] = straight_cubic(p0, p1);
    cp.edges[1] = straight_cubic(p1, p2);
    cp.edges[2] = straight_cubic(p2, p3);
    cp.edges[3] = straight_cubic(p3, p0);
    cp.corners[0] = to_colour(c0);
    cp.corners[1] = to_colour(c1);
    cp.corners[2] = to_colour(c2);
    cp.corners[3] = to_colour(c3);
    out_.push_back(cp);
  }

  const ColourSample& f_;
  const MeshOptions& o_;
  std::vector<forest::CoonsPatch>& out_;
};

}  // namespace

void colour_mesh(const std::vector<PolyTrapezoid>& traps, const ColourSample& colour, const MeshOptions& options,
                 std::vector<forest::CoonsPatch>& out) {
  Mesher m(colour, options, out);
  for (const PolyTrapezoid& t : traps) {
    std::vector<double> xs{t.x0, t.x1};
    for (const Vec2& p : t.bottom) xs.push_back(p.x);
    for (const Vec2& p : t.top) xs.push_back(p.x);
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    for (size_t i = 0; i + 1 < xs.size(); ++i) {
      const double xa = xs[i], xb = xs[i + 1];
      if (!(xb > xa)) continue;
      m.column(xa, xb, polyline_y_at(t.bottom, xa), polyline_y_at(t.bottom, xb), polyline_y_at(t.top, xa), polyline_y_at(t.top, xb));
    }
  }
}

}  // namespace catoptric
