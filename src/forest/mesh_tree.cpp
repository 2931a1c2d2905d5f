#include "forest/mesh_tree.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <tuple>

namespace catoptric::forest {
namespace {

Point mid(const Point& a, const Point& b) { return {0.5 * (a.x + b.x), 0.5 * (a.y + b.y)}; }

Bezier line(const Point& a, const Point& b) {
  return {{a, {a.x + (b.x - a.x) / 3, a.y + (b.y - a.y) / 3}, {a.x + 2 * (b.x - a.x) / 3, a.y + 2 * (b.y - a.y) / 3}, b}};
}

using Key = std::tuple<size_t, double, double>;  // column, u, v (dyadic: exact in doubles)

struct Expander {
  const std::vector<uint8_t>& codes;
  const std::vector<Colour>& colours;
  size_t max_leaves;
  std::vector<CoonsPatch>& out;
  std::string* error;
  size_t next_code = 0, next_colour = 0;
  std::map<Key, size_t> seen;
  size_t column = 0;

  bool fail(const char* why) {
    if (error) *error = why;
    return false;
  }
  bool colour_of(double u, double v, Colour& c) {
    auto [it, fresh] = seen.try_emplace(Key{column, u, v}, next_colour);
    if (fresh) {
      if (next_colour >= colours.size()) return fail("mesh tree needs more vertex colours than stored");
      ++next_colour;
    }
    c = colours[it->second];
    return true;
  }
  bool node(const MeshPiece& p, double u0, double u1, double v0, double v1, int du, int dv) {
    if (next_code >= codes.size()) return fail("mesh tree codes end inside a tree");
    const uint8_t code = codes[next_code++];
    if (code == 0) {
      if (out.size() >= max_leaves) return fail("mesh tree has too many pieces");
      Colour c[4];
      if (!colour_of(u0, v0, c[0]) || !colour_of(u1, v0, c[1]) || !colour_of(u1, v1, c[2]) ||
          !colour_of(u0, v1, c[3]))
        return false;
      out.push_back(piece_patch(p, c));
      return true;
    }
    if (code == 1) {
      if (du >= kMaxMeshTreeDepth) return fail("mesh tree nests too deep");
      MeshPiece l, r;
      split_piece_u(p, l, r);
      const double um = 0.5 * (u0 + u1);
      return node(l, u0, um, v0, v1, du + 1, dv) && node(r, um, u1, v0, v1, du + 1, dv);
    }
    if (code == 2) {
      if (dv >= kMaxMeshTreeDepth) return fail("mesh tree nests too deep");
      MeshPiece lo, hi;
      split_piece_v(p, lo, hi);
      const double vm = 0.5 * (v0 + v1);
      return node(lo, u0, u1, v0, vm, du, dv + 1) && node(hi, u0, u1, vm, v1, du, dv + 1);
    }
    return fail("mesh tree code outside 0..2");
  }
};

}  // namespace

std::vector<MeshPiece> mesh_columns(const std::vector<Trapezoid>& traps) {
  std::vector<MeshPiece> out;
  for (const Trapezoid& t : traps) {
    if (t.bottom.empty() || t.top.empty() || !(t.x1 > t.x0)) continue;
    std::vector<double> xs{t.x0, t.x1};
    for (const Bezier& b : t.bottom) xs.push_back(b.p[3].x);
    for (const Bezier& b : t.top) xs.push_back(b.p[3].x);
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    const std::vector<std::vector<Bezier>> sides{t.bottom, t.top};
    for (size_t i = 0; i + 1 < xs.size(); ++i) {
      const double xa = std::max(xs[i], t.x0), xb = std::min(xs[i + 1], t.x1);
      if (!(xb > xa)) continue;
      const auto b = restrict_to_slab(sides, {{0, false}}, xa, xb);
      const auto u = restrict_to_slab(sides, {{1, false}}, xa, xb);
      if (b.size() != 1 || u.size() != 1) continue;  // a zero-width sliver between joints
      out.push_back({b[0], u[0]});
    }
  }
  return out;
}

void split_piece_u(const MeshPiece& p, MeshPiece& left, MeshPiece& right) {
  split_bezier(p.bottom, 0.5, left.bottom, right.bottom);
  split_bezier(p.top, 0.5, left.top, right.top);
}

void split_piece_v(const MeshPiece& p, MeshPiece& lower, MeshPiece& upper) {
  Bezier m;
  for (int k = 0; k < 4; ++k) m.p[k] = mid(p.bottom.p[k], p.top.p[k]);
  lower = {p.bottom, m};
  upper = {m, p.top};
}

CoonsPatch piece_patch(const MeshPiece& p, const Colour corners[4]) {
  CoonsPatch cp;
  const Bezier& B = p.bottom;
  const Bezier& T = p.top;
  cp.edges[0] = B;
  cp.edges[1] = line(B.p[3], T.p[3]);
  cp.edges[2] = {{T.p[3], T.p[2], T.p[1], T.p[0]}};
  cp.edges[3] = line(T.p[0], B.p[0]);
  for (int k = 0; k < 4; ++k) cp.corners[k] = corners[k];
  return cp;
}

bool expand_mesh_tree(const std::vector<MeshPiece>& columns, const std::vector<uint8_t>& codes,
                      const std::vector<Colour>& vertex_colours, size_t max_leaves,
                      std::vector<CoonsPatch>& out, std::string* error) {
  out.clear();
  Expander e{codes, vertex_colours, max_leaves, out, error, 0, 0, {}, 0};
  for (e.column = 0; e.column < columns.size(); ++e.column)
    if (!e.node(columns[e.column], 0, 1, 0, 1, 0, 0)) return false;
  if (e.next_code != codes.size()) return e.fail("mesh tree codes left over after the last column");
  if (e.next_colour != vertex_colours.size()) return e.fail("more vertex colours than tree vertices");
  return true;
}

const std::vector<CoonsPatch>& patch_mesh(const Patch& patch, std::vector<CoonsPatch>& scratch) {
  if (!patch.colour.compact()) return patch.colour.mesh;
  scratch.clear();
  std::string error;
  if (!expand_mesh_tree(mesh_columns(patch.trapezoids), patch.colour.tree, patch.colour.tree_colours,
                        size_t(-1), scratch, &error))
    throw std::logic_error("a compact colour mesh that does not expand: " + error);
  return scratch;
}

}  // namespace catoptric::forest
