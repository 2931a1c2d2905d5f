#include "methods/shared/limb_estimates.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "region/chain_shading.hpp"
#include "region/region_locator.hpp"

namespace catoptric {

CellColour chain_cell_colour(const Scene& scene, const Camera& camera, const std::vector<int>& string,
                             int max_depth) {
  return [&scene, camera, &string, max_depth](Vec2 p, CellShade& c) {
    ChainColour cc;
    if (!chain_colour(scene, camera, string, max_depth, p.x, p.y, cc)) return false;
    c = {cc.total - cc.escape, cc.total};
    return true;
  };
}

std::vector<LimbEstimate> limb_estimates(const MirrorSampler& mirrors, const SampledNode& node, const Region& cell,
                                         const std::vector<Box2>& leaves, const CellColour& cell_colour,
                                         const LimbEstimateOptions& opt) {
  std::vector<LimbEstimate> out;
  if (cell.empty()) return out;
  const BBox2 cb = cell.bbox();
  const int n = std::max(1, opt.samples);
  std::vector<int> path;  // the spheres one sample's mirror ray hits, reused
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
  // Which samples lie in the cell: its edges bucketed by rows of leaves.
  const RegionLocator in_cell(cell, leaves.empty() ? 1.0 : leaves.front().hi.y - leaves.front().lo.y);
  for (const Box2& leaf : leaves) {
    if (leaf.hi.x < cb.x0 || leaf.lo.x > cb.x1 || leaf.hi.y < cb.y0 || leaf.lo.y > cb.y1) continue;
    Rgb sum(0.0), shown(0.0);
    int count = 0;
    // A leaf no edge of the cell meets lies wholly inside it or wholly outside: one point tells.
    // (The box widened by a grid step: the leaf's rectangle below has its corners rounded to
    // the grid.)
    const double g = cell.grid().unit;
    const bool cut = in_cell.meets_edges({leaf.lo.x - g, leaf.lo.y - g, leaf.hi.x + g, leaf.hi.y + g});
    if (!cut && !in_cell.contains(leaf.center())) continue;
    // The leaf's samples on an m x m grid; their colours' range per channel.
    Rgb lo(0.0), hi(0.0);
    const auto take = [&](int m) {
      sum = shown = lo = hi = Rgb(0.0), count = 0;
      for (int j = 0; j < m; ++j)
        for (int i = 0; i < m; ++i) {
          const Vec2 p{leaf.lo.x + (i + 0.5) / m * (leaf.hi.x - leaf.lo.x),
                       leaf.lo.y + (j + 0.5) / m * (leaf.hi.y - leaf.lo.y)};
          if (cut && !in_cell.contains(p)) continue;
          Rgb below;
          CellShade shade;
          if (!mirrors.at(node.string, node.level, node.weight, p, below, &path)) continue;
          if (!path.empty() && std::find(node.children.begin(), node.children.end(), path[0]) != node.children.end())
            continue;  // into a built child's region
          if (!cell_colour(p, shade)) continue;
          const Rgb c = shade.own + below;
          lo = count == 0 ? c : glm::min(lo, c), hi = count == 0 ? c : glm::max(hi, c);
          sum += c, shown += shade.shown, ++count;
        }
      return m;
    };
    int m = take(n);
    // Samples that disagree by more than `refine_spread` (a reflection's edge or a sliver
    // through the leaf): the mean again from twice as many per side, which halves the error of
    // an edge's share; again while the spacing is above `min_spacing`, or while the last
    // doubling moved the leaf's pixel by more than `settled_change` (what it moves is about the
    // error left: halving an error e moves the mean by e / 2 and leaves e / 2).
    const double side = std::max(leaf.hi.x - leaf.lo.x, leaf.hi.y - leaf.lo.y);
    Rgb before(0.0);
    double before_share = 0;
    for (int refined = 0; opt.refine_spread > 0 && count > 1; ++refined) {
      const Rgb spread = hi - lo;
      if (std::max({spread.x, spread.y, spread.z}) <= opt.refine_spread) break;
      if (refined > 0) {
        if (m > kMostRefinedSamples / 2) break;
        const Rgb moved = sum / double(count) - before;
        const double share = std::max(before_share, double(count) / (m * m));
        const bool settled = !(opt.settled_change >= 0) ||
                             share * std::max({std::abs(moved.x), std::abs(moved.y), std::abs(moved.z)}) <=
                                 opt.settled_change;
        if (side / m <= opt.min_spacing && settled) break;
      }
      before = sum / double(count), before_share = double(count) / (m * m);
      m = take(2 * m);
    }
    if (count == 0) continue;
    const Rgb total = sum / double(count), change = (sum - shown) / double(count);
    // What the estimate changes in the leaf's pixel: the change over the leaf's share in the cell.
    const double share = double(count) / (m * m);
    if (share * std::max({std::abs(change.x), std::abs(change.y), std::abs(change.z)}) < opt.min_change) continue;
    // A leaf that no edge of the cell meets, with its samples inside, lies wholly in the cell.
    Region piece = Region::rectangle(cell.grid(), leaf.lo.x, leaf.lo.y, leaf.hi.x, leaf.hi.y);
    if (share < 1 || cut) piece = piece.intersect(tile_of(leaf));
    if (piece.empty()) continue;
    out.push_back({std::move(piece), total, change});
  }
  return out;
}

}  // namespace catoptric
