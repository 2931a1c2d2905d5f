// Which cells of a grid a region may touch: every cell the region meets (a cell an edge
// passes through, or whose centre line lies inside), dilated by one cell, kept as spans of
// cells per row, with a coarse table of blocks of kBlock x kBlock cells for large boxes.
// Conservative: a box it says misses the region does. The cell search (region/child_search.hpp)
// uses it to drop cells outside the parent's visible region, where the parent is hidden or
// absent, before any candidate is bounded there.
//
// Its cost follows the region's outline and the box's rows, not the box's area: at 4096 px a
// base sphere's box is millions of leaves, and a table per cell (the first version: the
// region's exact coverage per cell and a summed-area table) cost a fifth of the build in
// zeroing and page faults.
#pragma once

#include <utility>
#include <vector>

#include "contour/reflection_field.hpp"
#include "region/region.hpp"

namespace catoptric {

class RegionMask {
 public:
  // `box` is the grid's extent, `cell` its cell size. The region must lie in `box`: a box
  // wholly outside it is said to miss the region, and one partly outside is judged by the part
  // inside (a region partly outside is clamped to the box's edge cells, which is conservative).
  RegionMask(const Region& region, const Box2& box, double cell);
  // The box [x0, x1] x [y0, y1] may meet the region.
  bool may_meet(double x0, double y0, double x1, double y1) const;

  // Boxes over more rows than this are judged by the blocks (coarser, still conservative).
  static constexpr int kExactRows = 8;
  static constexpr int kBlock = 8;

 private:
  bool row_meets(int r, int c0, int c1) const;
  bool blocks_meet(int r0, int c0, int r1, int c1) const;

  Box2 box_;
  double cell_;
  int nx_ = 0, ny_ = 0;
  // Row r's cells: spans_[row_begin_[r] .. row_begin_[r + 1]), disjoint, ascending, inclusive.
  std::vector<std::pair<int, int>> spans_;
  std::vector<size_t> row_begin_;
  int bx_ = 0, by_ = 0;
  std::vector<int> block_sum_;  // (by + 1) x (bx + 1) summed-area table of blocks with a cell on
};

}  // namespace catoptric
