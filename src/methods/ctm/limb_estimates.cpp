#include "methods/ctm/limb_estimates.hpp"

#include <algorithm>
#include <cmath>
#include <map>


namespace catoptric {
namespace {

// The eye ray through p as the ray tracer follows it: its colour, and whether its path runs
// through `string` (Sn first from the eye) and then not into one of `children`.
bool sample_in_cell(const RayTracer& rt, const std::vector<int>& string, const std::vector<int>& children,
                    Vec2 p, Rgb& colour, std::vector<int>& path) {
  colour = rt.trace(rt.camera().eye_ray(p.x, p.y), nullptr, &path);
  const size_t level = string.size() - 1;
  if (path.size() <= level) return false;
  for (size_t k = 0; k <= level; ++k)
    if (path[k] != string[level - k]) return false;  // not this node
  // Not into a built child's region.
  return path.size() == level + 1 || std::find(children.begin(), children.end(), path[level + 1]) == children.end();
}

}  // namespace

std::vector<LimbEstimate> limb_estimates(const RayTracer& rt, const std::vector<int>& string,
                                         const std::vector<int>& children, const Region& cell,
                                         const std::vector<Box2>& leaves, const CellColour& cell_colour,
                                         const LimbEstimateOptions& opt) {
  std::vector<LimbEstimate> out;
  if (cell.empty()) return out;
  const BBox2 cb = cell.bbox();
  const int n = std::max(1, opt.samples);
  std::vector<int> path;  // one sample's spheres, reused
  // The cell cut to tiles of kTile x kTile leaves first, so that each leaf is cut from a small
  // piece instead of the whole cell.
  constexpr int kTile = 8;
  std::map<std::pair<int64_t, int64_t>, Region> tiles;
  auto tile_of = [&](const Box2& leaf) -> const Region& {
    const double side = kTile * std::max(leaf.hi.x - leaf.lo.x, leaf.hi.y - leaf.lo.y);
    const int64_t tx = int64_t(std::floor((leaf.lo.x - cb.x0) / side)), ty = int64_t(std::floor((leaf.lo.y - cb.y0) / side));
    auto [it, fresh] = tiles.try_emplace({tx, ty}, cell.grid());
    if (fresh) {
      // A leaf's margin around the tile: leaves are not aligned with it.
      const double x0 = cb.x0 + tx * side, y0 = cb.y0 + ty * side, m = side / kTile;
      it->second = Region::rectangle(cell.grid(), x0 - m, y0 - m, x0 + side + m, y0 + side + m).intersect(cell);
    }
    return it->second;
  };
  for (const Box2& leaf : leaves) {
    if (leaf.hi.x < cb.x0 || leaf.lo.x > cb.x1 || leaf.hi.y < cb.y0 || leaf.lo.y > cb.y1) continue;
    Rgb sum(0.0), shown(0.0);
    int count = 0;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Vec2 p{leaf.lo.x + (i + 0.5) / n * (leaf.hi.x - leaf.lo.x),
                     leaf.lo.y + (j + 0.5) / n * (leaf.hi.y - leaf.lo.y)};
        Rgb c, s;
        if (!sample_in_cell(rt, string, children, p, c, path)) continue;
        if (!cell_colour(p, s)) continue;
        sum += c, shown += s, ++count;
      }
    if (count == 0) continue;
    const Rgb total = sum / double(count), change = (sum - shown) / double(count);
    // What the estimate changes in the leaf's pixel: the change over the leaf's share in the cell.
    const double share = double(count) / (n * n);
    if (share * std::max({std::abs(change.x), std::abs(change.y), std::abs(change.z)}) < opt.min_change) continue;
    Region piece = Region::rectangle(cell.grid(), leaf.lo.x, leaf.lo.y, leaf.hi.x, leaf.hi.y).intersect(tile_of(leaf));
    if (piece.empty()) continue;
    out.push_back({std::move(piece), total, change});
  }
  return out;
}

}  // namespace catoptric
