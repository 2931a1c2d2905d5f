#include "common/chain_detour.hpp"

#include <algorithm>
#include <cmath>

#include "forest/mesh_tree.hpp"

namespace catoptric::drivers {

namespace {

using forest::Bezier;
using forest::Point;

Bezier straight(const Point& a, const Point& b) {
  return {{a,
           {a.x + (b.x - a.x) / 3, a.y + (b.y - a.y) / 3},
           {a.x + 2 * (b.x - a.x) / 3, a.y + 2 * (b.y - a.y) / 3},
           b}};
}

bool same(const Point& a, const Point& b, double eps) {
  return std::abs(a.x - b.x) <= eps && std::abs(a.y - b.y) <= eps;
}

// Appends `b` to the path that has reached `at`: joined exactly when they meet within eps,
// else by a line.
void append(std::vector<Bezier>& path, Point& at, Bezier b, double eps) {
  if (same(at, b.p[0], eps))
    b.p[0] = at;
  else
    path.push_back(straight(at, b.p[0]));
  path.push_back(b);
  at = b.p[3];
}

}  // namespace

std::vector<Bezier> chain_detour(const std::vector<std::vector<Bezier>>& chains, uint32_t chain,
                                 const forest::Patch& cell) {
  if (chain >= chains.size() || chains[chain].empty()) return {};
  const std::vector<Bezier>& c = chains[chain];
  const Point first = c.front().p[0], last = c.back().p[3];
  if (first.x == last.x) return {};
  const bool left_to_right = first.x < last.x;
  const Point left = left_to_right ? first : last, right = left_to_right ? last : first;
  // The cell's trapezoids with the chain as bottom or top, left to right.
  std::vector<const forest::Trapezoid*> along;
  for (const forest::Trapezoid& t : cell.trapezoids) {
    const bool bottom = t.bottom_chains.size() == 1 && t.bottom_chains[0].chain == chain;
    const bool top = t.top_chains.size() == 1 && t.top_chains[0].chain == chain;
    if (bottom || top) along.push_back(&t);
  }
  std::sort(along.begin(), along.end(), [](auto* a, auto* b) { return a->x0 < b->x0; });
  const double span = right.x - left.x,
               eps = 1e-9 * std::max({span, std::abs(left.y), std::abs(right.y), 1e-300});
  if (along.empty() || along.front()->x0 > left.x + eps || along.back()->x1 < right.x - eps)
    return {};
  std::vector<Bezier> path;
  Point at = left;
  double reached = left.x;
  for (const forest::Trapezoid* t : along) {
    if (t->x0 > reached + eps) return {};  // a gap: the trapezoids miss part of the chain
    for (const forest::MeshPiece& column : forest::mesh_columns({*t})) {
      forest::MeshPiece lower, upper;
      forest::split_piece_v(column, lower, upper);
      append(path, at, lower.top, eps);  // lower.top: the column's midline
    }
    reached = std::max(reached, t->x1);
  }
  if (path.empty()) return {};
  if (same(at, right, eps))
    path.back().p[3] = right;
  else
    path.push_back(straight(at, right));
  if (!left_to_right) {
    std::reverse(path.begin(), path.end());
    for (Bezier& b : path) std::swap(b.p[0], b.p[3]), std::swap(b.p[1], b.p[2]);
  }
  return path;
}

}  // namespace catoptric::drivers
