#include "methods/ctm/colour_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>

#include "methods/ctm/forest_values.hpp"
#include "forest/mesh_tree.hpp"
#include "core/bezier.hpp"

namespace catoptric {
namespace {

Vec2 v2(const forest::Point& p) { return {p.x, p.y}; }
Cubic to_cubic(const forest::Bezier& b) { return {{v2(b.p[0]), v2(b.p[1]), v2(b.p[2]), v2(b.p[3])}}; }

class Mesher {
 public:
  Mesher(const ColourSample& f, const MeshOptions& o, forest::ColourField& out) : f_(f), o_(o), out_(out) {}

  void column(size_t index, const forest::MeshPiece& c) {
    column_ = index;
    bottom_ = to_cubic(c.bottom);
    top_ = to_cubic(c.top);
    node(c, 0, 1, 0, 1, 0, 0);
  }

 private:
  // The column's point at (u, v), and the colour there (memoised: a vertex shared by pieces
  // gets one colour).
  Vec2 at(double u, double v) const { return (1 - v) * bottom_.eval(u) + v * top_.eval(u); }
  Rgb colour(double u, double v) {
    auto [it, fresh] = memo_.try_emplace({column_, u, v}, Rgb(0.0));
    if (fresh) it->second = sample(at(u, v), at(0.5 * (u + 0.5), 0.5));
    return it->second;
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

  void node(const forest::MeshPiece& p, double u0, double u1, double v0, double v1, int du, int dv) {
    const Rgb c0 = colour(u0, v0), c1 = colour(u1, v0), c2 = colour(u1, v1), c3 = colour(u0, v1);
    const double width = std::max(length(v2(p.bottom.p[3]) - v2(p.bottom.p[0])), length(v2(p.top.p[3]) - v2(p.top.p[0])));
    const double height = std::max(length(v2(p.top.p[0]) - v2(p.bottom.p[0])), length(v2(p.top.p[3]) - v2(p.bottom.p[3])));
    const bool can_u = du < o_.max_depth && width > o_.min_size;
    const bool can_v = dv < o_.max_depth && height > o_.min_size;
    // A piece that may not split is a leaf whatever its error: its check points are not sampled.
    if (!can_u && !can_v) return leaf(u0, u1, v0, v1);
    const Vec2 inner = at(0.5 * (u0 + u1), 0.5 * (v0 + v1));
    auto err = [&](double s, double t) {
      const Rgb want = sample(at(u0 + s * (u1 - u0), v0 + t * (v1 - v0)), inner);
      const Rgb got = (1 - s) * (1 - t) * c0 + s * (1 - t) * c1 + s * t * c2 + (1 - s) * t * c3;
      const Rgb d = glm::abs(want - got);
      return std::max(d.x, std::max(d.y, d.z));
    };
    const double err_u = std::max(err(0.5, 0), err(0.5, 1));
    const double err_v = std::max(err(0, 0.5), err(1, 0.5));
    // The quarter points too: a field that bends twice across a piece (a limb's fall-off
    // against a highlight) can agree with the bilinear one at the centre and midpoints.
    const double quarters = std::max(std::max(err(0.25, 0.25), err(0.75, 0.25)),
                                     std::max(err(0.25, 0.75), err(0.75, 0.75)));
    const double worst = std::max(std::max(err(0.5, 0.5), quarters), std::max(err_u, err_v));
    if (worst > o_.colour_tol) {
      if (can_u && (err_u >= err_v || !can_v)) {
        out_.tree.push_back(1);
        forest::MeshPiece l, r;
        forest::split_piece_u(p, l, r);
        const double um = 0.5 * (u0 + u1);
        node(l, u0, um, v0, v1, du + 1, dv);
        node(r, um, u1, v0, v1, du + 1, dv);
      } else {
        out_.tree.push_back(2);
        forest::MeshPiece lo, hi;
        forest::split_piece_v(p, lo, hi);
        const double vm = 0.5 * (v0 + v1);
        node(lo, u0, u1, v0, vm, du, dv + 1);
        node(hi, u0, u1, vm, v1, du, dv + 1);
      }
      return;
    }
    leaf(u0, u1, v0, v1);
  }

  void leaf(double u0, double u1, double v0, double v1) {
    out_.tree.push_back(0);
    // Vertex colours in the order leaves first meet them (mesh_tree.hpp).
    for (auto [u, v] : {std::pair{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}})
      if (listed_.insert({column_, u, v}).second) out_.tree_colours.push_back(to_colour(colour(u, v)));
  }

  const ColourSample& f_;
  const MeshOptions& o_;
  forest::ColourField& out_;
  size_t column_ = 0;
  Cubic bottom_, top_;  // the current column's cubics
  std::map<std::tuple<size_t, double, double>, Rgb> memo_;
  std::set<std::tuple<size_t, double, double>> listed_;
};

}  // namespace

void colour_mesh(const std::vector<forest::Trapezoid>& traps, const ColourSample& colour,
                 const MeshOptions& options, forest::ColourField& field, bool expand) {
  field.tree.clear();
  field.tree_colours.clear();
  const std::vector<forest::MeshPiece> columns = forest::mesh_columns(traps);
  Mesher m(colour, options, field);
  for (size_t i = 0; i < columns.size(); ++i) m.column(i, columns[i]);
  if (!expand) return;
  std::string error;
  if (!forest::expand_mesh_tree(columns, field.tree, field.tree_colours, SIZE_MAX, field.mesh, &error))
    throw std::logic_error("colour_mesh: " + error);  // the tree was built just above
}

}  // namespace catoptric
