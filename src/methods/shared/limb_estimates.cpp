#include "methods/shared/limb_estimates.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>

#include "methods/shared/nested_samples.hpp"
#include "region/chain_shading.hpp"
#include "region/region_locator.hpp"

namespace catoptric {

namespace {

// A leaf's samples: their sum, what the cell shows at them, how many count, on an m x m grid.
struct LeafMeasure {
  Rgb sum{0.0}, shown{0.0};
  int count = 0, m = 0;
};

// Samples the leaves of one node's cell, refining each as LimbEstimateOptions says. The grids
// are nested (methods/shared/nested_samples.hpp), so a refined leaf keeps the samples it has.
class LeafSampler {
 public:
  LeafSampler(const MirrorSampler& mirrors, const SampledNode& node, const CellShading& shading,
              const RegionLocator& in_cell, const LimbEstimateOptions& opt)
      : mirrors_(mirrors),
        node_(node),
        shading_(shading),
        in_cell_(in_cell),
        opt_(opt),
        grid_(std::max(1, opt.samples), kMostRefinedSamples),
        taken_(size_t(grid_.finest()) * size_t(grid_.finest())) {}

  int coarsest() const { return grid_.coarsest(); }

  // `cut`: an edge of the cell meets the leaf, so each sample is tested against the cell.
  // `finer`: start at twice the coarsest grid (a leaf sampled again beside varied neighbours).
  LeafMeasure measure(const Box2& leaf, bool cut, bool finer = false) {
    ++leaf_serial_;
    LeafMeasure r = take(leaf, cut, finer ? 2 * grid_.coarsest() : grid_.coarsest());
    // Samples that disagree by more than `refine_spread` (a reflection's edge or a sliver
    // through the leaf): the mean again from twice as many per side, which halves the error of
    // an edge's share; again while the spacing is above `min_spacing`, or while the last
    // doubling moved the leaf's pixel by more than `settled_change` (what it moves is about the
    // error left: halving an error e moves the mean by e / 2 and leaves e / 2).
    const double side = std::max(leaf.hi.x - leaf.lo.x, leaf.hi.y - leaf.lo.y);
    Rgb before(0.0);
    double before_share = 0;
    for (int refined = 0; opt_.refine_spread > 0 && r.count > 1; ++refined) {
      const Rgb spread = hi_ - lo_;
      if (std::max({spread.x, spread.y, spread.z}) <= opt_.refine_spread) break;
      if (refined > 0) {
        if (r.m > kMostRefinedSamples / 2) break;
        const Rgb moved = r.sum / double(r.count) - before;
        const double share = std::max(before_share, double(r.count) / (r.m * r.m));
        const bool settled =
            !(opt_.settled_change >= 0) ||
            share * std::max({std::abs(moved.x), std::abs(moved.y), std::abs(moved.z)}) <=
                opt_.settled_change;
        if (side / r.m <= opt_.min_spacing && settled) break;
      }
      before = r.sum / double(r.count), before_share = double(r.count) / (r.m * r.m);
      r = take(leaf, cut, 2 * r.m);
    }
    return r;
  }

 private:
  struct Taken {
    size_t leaf = SIZE_MAX;  // the serial number of the leaf it was taken in
    bool valid = false;
    Rgb colour{0.0}, shown{0.0};
  };

  // The leaf's samples on the m x m grid; their colours' range per channel in lo_, hi_.
  LeafMeasure take(const Box2& leaf, bool cut, int m) {
    LeafMeasure r;
    r.m = m;
    lo_ = hi_ = Rgb(0.0);
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        const SamplePoint sp = grid_.point(m, i, j);
        Taken fresh;
        Taken& t = sp.cell >= 0 ? taken_[size_t(sp.cell)] : fresh;
        if (t.leaf != leaf_serial_) {
          t.leaf = leaf_serial_;
          const Vec2 p{leaf.lo.x + sp.u * (leaf.hi.x - leaf.lo.x),
                       leaf.lo.y + sp.v * (leaf.hi.y - leaf.lo.y)};
          t.valid = sample(p, cut, t.colour, t.shown);
        }
        if (!t.valid) continue;
        lo_ = r.count == 0 ? t.colour : glm::min(lo_, t.colour);
        hi_ = r.count == 0 ? t.colour : glm::max(hi_, t.colour);
        r.sum += t.colour, r.shown += t.shown, ++r.count;
      }
    return r;
  }

  // One sample at p: false where it is outside the cell, the chain misses or the mirror ray
  // goes on into a built child's region; else its colour and what the cell shows there.
  bool sample(Vec2 p, bool cut, Rgb& colour, Rgb& cell_shows) {
    if (cut && !in_cell_.contains(p)) return false;
    Rgb below;
    CellShade shade = shading_.value;
    if (shading_.constant) {
      if (!mirrors_.at(node_.string, node_.level, node_.weight, p, below, &path_)) return false;
    } else {
      ChainColour cc;
      if (!mirrors_.at_with_chain(node_.string, node_.level, node_.weight, p, below, cc, &path_))
        return false;
      shade = {cc.total - cc.escape, cc.total};
    }
    if (!path_.empty() &&
        std::find(node_.children.begin(), node_.children.end(), path_[0]) != node_.children.end())
      return false;  // into a built child's region
    colour = shade.own + below, cell_shows = shade.shown;
    return true;
  }

  const MirrorSampler& mirrors_;
  const SampledNode& node_;
  const CellShading& shading_;
  const RegionLocator& in_cell_;
  const LimbEstimateOptions& opt_;
  NestedSampleGrid grid_;
  std::vector<Taken> taken_;  // by cell of the finest grid
  size_t leaf_serial_ = 0;
  std::vector<int> path_;  // the spheres one sample's mirror ray hits, reused
  Rgb lo_{0.0}, hi_{0.0};
};

}  // namespace

std::vector<LimbEstimate> limb_estimates(const MirrorSampler& mirrors, const SampledNode& node,
                                         const Region& cell, const std::vector<Box2>& leaves,
                                         const CellShading& shading,
                                         const LimbEstimateOptions& opt) {
  std::vector<LimbEstimate> out;
  if (cell.empty()) return out;
  const BBox2 cb = cell.bbox();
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
  LeafSampler sampler(mirrors, node, shading, in_cell, opt);
  struct Measured {
    const Box2* leaf;
    bool cut;
    LeafMeasure r;
  };
  std::vector<Measured> measured;
  std::set<std::pair<int64_t, int64_t>> refined;  // leaves sampled again, by place on their grid
  const auto place = [](const Box2& leaf, int dx, int dy) {
    const double w = leaf.hi.x - leaf.lo.x, h = leaf.hi.y - leaf.lo.y;
    return std::pair<int64_t, int64_t>{std::llround(leaf.lo.x / w) + dx,
                                       std::llround(leaf.lo.y / h) + dy};
  };
  for (const Box2& leaf : leaves) {
    if (leaf.hi.x < cb.x0 || leaf.lo.x > cb.x1 || leaf.hi.y < cb.y0 || leaf.lo.y > cb.y1) continue;
    // A leaf no edge of the cell meets lies wholly inside it or wholly outside: one point tells.
    // (The box widened by a grid step: the leaf's rectangle below has its corners rounded to
    // the grid.)
    const double g = cell.grid().unit;
    const bool cut = in_cell.meets_edges({leaf.lo.x - g, leaf.lo.y - g, leaf.hi.x + g, leaf.hi.y + g});
    if (!cut && !in_cell.contains(leaf.center())) continue;
    measured.push_back({&leaf, cut, sampler.measure(leaf, cut)});
    if (measured.back().r.m > sampler.coarsest()) refined.insert(place(leaf, 0, 0));
  }
  // A sliver along the limb thinner than the coarsest grid's rows can pass between all of a
  // leaf's samples; it runs on through the leaves along the limb, and where it shows in their
  // samples they are sampled again. A leaf the cell's outline crosses, not sampled again
  // itself, with at least `beside_refined` such neighbours (of its eight) is sampled again from
  // twice the coarsest grid (docs/ctm.md, "Edges of small balls").
  if (opt.beside_refined > 0)
    for (Measured& m : measured) {
      if (!m.cut || m.r.m > sampler.coarsest()) continue;
      int beside = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          beside += (dx != 0 || dy != 0) && refined.count(place(*m.leaf, dx, dy));
      if (beside >= opt.beside_refined) m.r = sampler.measure(*m.leaf, m.cut, true);
    }
  for (const Measured& m : measured) {
    const Box2& leaf = *m.leaf;
    const bool cut = m.cut;
    const LeafMeasure& r = m.r;
    if (r.count == 0) continue;
    const Rgb total = r.sum / double(r.count), change = (r.sum - r.shown) / double(r.count);
    // What the estimate changes in the leaf's pixel: the change over the leaf's share in the cell.
    const double share = double(r.count) / (r.m * r.m);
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
