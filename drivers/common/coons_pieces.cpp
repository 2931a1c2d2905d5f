#include "common/coons_pieces.hpp"

#include <algorithm>
#include <cmath>

namespace catoptric::drivers {

namespace {

using forest::Bezier;
using forest::Colour;
using forest::CoonsPatch;
using forest::lerp;
using forest::Point;

Point add(Point a, Point b) {
  return {a.x + b.x, a.y + b.y};
}
Point sub(Point a, Point b) {
  return {a.x - b.x, a.y - b.y};
}
Point mul(Point a, double k) {
  return {a.x * k, a.y * k};
}

Point bezier_at(const Bezier& b, double t) {
  const double s = 1 - t;
  return add(add(mul(b.p[0], s * s * s), mul(b.p[1], 3 * s * s * t)),
             add(mul(b.p[2], 3 * s * t * t), mul(b.p[3], t * t * t)));
}

Bezier reversed(const Bezier& b) {
  return {{b.p[3], b.p[2], b.p[1], b.p[0]}};
}

// The cubic a straight segment is, in Bezier form.
Bezier line_cubic(Point a, Point b) {
  return {{a, lerp(a, b, 1.0 / 3), lerp(a, b, 2.0 / 3), b}};
}

// The part of b over [t0, t1], by two de Casteljau splits.
Bezier sub_curve(const Bezier& b, double t0, double t1) {
  auto split_left = [](const Bezier& c, double t) {
    const Point a = lerp(c.p[0], c.p[1], t), m = lerp(c.p[1], c.p[2], t),
                e = lerp(c.p[2], c.p[3], t);
    const Point d = lerp(a, m, t), f = lerp(m, e, t);
    return Bezier{{c.p[0], a, d, lerp(d, f, t)}};
  };
  auto split_right = [](const Bezier& c, double t) {
    const Point a = lerp(c.p[0], c.p[1], t), m = lerp(c.p[1], c.p[2], t),
                e = lerp(c.p[2], c.p[3], t);
    const Point d = lerp(a, m, t), f = lerp(m, e, t);
    return Bezier{{lerp(d, f, t), f, e, c.p[3]}};
  };
  if (t0 <= 0 && t1 >= 1) return b;
  const Bezier left = t1 >= 1 ? b : split_left(b, t1);
  if (t0 <= 0) return left;
  return split_right(left, t0 / t1);
}

// Patch sides as functions of their own parameter: bottom B(u), top T(u), left L(v), right R(v).
struct Sides {
  Bezier bottom, top, left, right;
  Point c[4];
};

Sides sides_of(const CoonsPatch& p) {
  Sides s;
  s.bottom = p.edges[0];
  s.right = p.edges[1];
  s.top = reversed(p.edges[2]);
  s.left = reversed(p.edges[3]);
  for (int k = 0; k < 4; ++k) s.c[k] = p.edges[k].p[0];
  return s;
}

// The cubic u -> S(u, v) for fixed v, as a Bezier over u in [0, 1].
Bezier iso_v(const Sides& s, double v) {
  const Point l = bezier_at(s.left, v), r = bezier_at(s.right, v);
  const Point a = lerp(s.c[0], s.c[3], v), b = lerp(s.c[1], s.c[2], v);  // bilinear term
  const Bezier lr = line_cubic(l, r), ab = line_cubic(a, b);
  Bezier out;
  for (int k = 0; k < 4; ++k)
    out.p[k] = sub(add(lerp(s.bottom.p[k], s.top.p[k], v), lr.p[k]), ab.p[k]);
  return out;
}

// The cubic v -> S(u, v) for fixed u, as a Bezier over v in [0, 1].
Bezier iso_u(const Sides& s, double u) {
  const Point bt = bezier_at(s.bottom, u), tp = bezier_at(s.top, u);
  const Point a = lerp(s.c[0], s.c[1], u), b = lerp(s.c[3], s.c[2], u);
  const Bezier bt_line = line_cubic(bt, tp), ab = line_cubic(a, b);
  Bezier out;
  for (int k = 0; k < 4; ++k)
    out.p[k] = sub(add(lerp(s.left.p[k], s.right.p[k], u), bt_line.p[k]), ab.p[k]);
  return out;
}

Colour bilinear(const CoonsPatch& p, double u, double v) {
  const Colour* c = p.corners;
  auto mix = [&](double a, double b, double cc, double d) {
    return (1 - u) * (1 - v) * a + u * (1 - v) * b + u * v * cc + (1 - u) * v * d;
  };
  return {mix(c[0].r, c[1].r, c[2].r, c[3].r), mix(c[0].g, c[1].g, c[2].g, c[3].g),
          mix(c[0].b, c[1].b, c[2].b, c[3].b)};
}

struct Splitter {
  const CoonsPatch& patch;
  Sides sides;
  double tolerance;
  double min_size;
  std::vector<FlatPiece>& out;

  // Extent of the sub-patch's corners and edge midpoints, a cheap size estimate.
  bool small(double u0, double u1, double v0, double v1) const {
    if (!(min_size > 0)) return false;
    double x_lo = 1e300, x_hi = -1e300, y_lo = 1e300, y_hi = -1e300;
    for (double u : {u0, (u0 + u1) / 2, u1})
      for (double v : {v0, (v0 + v1) / 2, v1}) {
        const Point q = bezier_at(iso_v(sides, v), u);
        x_lo = std::min(x_lo, q.x), x_hi = std::max(x_hi, q.x);
        y_lo = std::min(y_lo, q.y), y_hi = std::max(y_hi, q.y);
      }
    return x_hi - x_lo < min_size && y_hi - y_lo < min_size;
  }

  void run(double u0, double u1, double v0, double v1, int depth_u, int depth_v) {
    const Colour c[4] = {bilinear(patch, u0, v0), bilinear(patch, u1, v0), bilinear(patch, u1, v1),
                         bilinear(patch, u0, v1)};
    // Bilinear fields take their extremes at the corners: the midrange is within half the
    // corner range everywhere in the piece.
    double range = 0, along_u = 0, along_v = 0;
    Colour mid;
    for (int k = 0; k < 3; ++k) {
      double lo = channel(c[0], k), hi = lo;
      for (int i = 1; i < 4; ++i)
        lo = std::min(lo, channel(c[i], k)), hi = std::max(hi, channel(c[i], k));
      range = std::max(range, hi - lo);
      along_u = std::max({along_u, std::abs(channel(c[1], k) - channel(c[0], k)),
                          std::abs(channel(c[2], k) - channel(c[3], k))});
      along_v = std::max({along_v, std::abs(channel(c[3], k) - channel(c[0], k)),
                          std::abs(channel(c[2], k) - channel(c[1], k))});
      (k == 0 ? mid.r : k == 1 ? mid.g : mid.b) = (lo + hi) / 2;
    }
    const bool can_u = depth_u > 0, can_v = depth_v > 0;
    if (range / 2 <= tolerance || (!can_u && !can_v) || small(u0, u1, v0, v1)) {
      emit(u0, u1, v0, v1, mid);
      return;
    }
    const double um = (u0 + u1) / 2, vm = (v0 + v1) / 2;
    if (can_u && (along_u >= along_v || !can_v)) {
      run(u0, um, v0, v1, depth_u - 1, depth_v);
      run(um, u1, v0, v1, depth_u - 1, depth_v);
    } else {
      run(u0, u1, v0, vm, depth_u, depth_v - 1);
      run(u0, u1, vm, v1, depth_u, depth_v - 1);
    }
  }

  // Piece edges: the patch's own edges where the piece touches them (exact), else iso-curves.
  void emit(double u0, double u1, double v0, double v1, Colour colour) {
    FlatPiece piece;
    piece.colour = colour;
    const Bezier bottom = v0 <= 0 ? sides.bottom : iso_v(sides, v0);
    const Bezier top = v1 >= 1 ? sides.top : iso_v(sides, v1);
    const Bezier left = u0 <= 0 ? sides.left : iso_u(sides, u0);
    const Bezier right = u1 >= 1 ? sides.right : iso_u(sides, u1);
    piece.edges[0] = sub_curve(bottom, u0, u1);
    piece.edges[1] = sub_curve(right, v0, v1);
    piece.edges[2] = reversed(sub_curve(top, u0, u1));
    piece.edges[3] = reversed(sub_curve(left, v0, v1));
    // Close the loop exactly despite rounding in the iso-curve evaluation.
    for (int k = 0; k < 4; ++k) piece.edges[k].p[3] = piece.edges[(k + 1) % 4].p[0];
    out.push_back(piece);
  }
};

}  // namespace

Point coons_point(const CoonsPatch& patch, double u, double v) {
  return bezier_at(iso_v(sides_of(patch), v), u);
}

Colour coons_colour(const CoonsPatch& patch, double u, double v) {
  return bilinear(patch, u, v);
}

void coons_flat_pieces(const CoonsPatch& patch, double tolerance, std::vector<FlatPiece>& out,
                       double min_size, int max_depth) {
  Splitter s{patch, sides_of(patch), tolerance, min_size, out};
  s.run(0, 1, 0, 1, max_depth, max_depth);
}

double piece_tolerance(const forest::Forest& forest) {
  return std::max(kPieceColourTolerance, forest.colour_tolerance);
}

}  // namespace catoptric::drivers
