// Which cells of a grid a region may touch: the region rasterised with exact area coverage at
// the search's leaf size, dilated by one cell, with a summed-area table so that "does this box
// meet the region?" costs four lookups. Conservative: a box it says misses the region does.
// The cell search (region/child_search.hpp) uses it to drop cells outside the parent's visible
// region, where the parent is hidden or absent, before any candidate is bounded there.
#pragma once

#include <vector>

#include "contour/reflection_field.hpp"
#include "region/region.hpp"

namespace catoptric {

class RegionMask {
 public:
  // `box` is the grid's extent, `cell` its cell size. The region must lie in `box`: a box
  // wholly outside it is said to miss the region, and one partly outside is judged by the part
  // inside.
  RegionMask(const Region& region, const Box2& box, double cell);
  // The box [x0, x1] x [y0, y1] may meet the region.
  bool may_meet(double x0, double y0, double x1, double y1) const;

 private:
  Box2 box_;
  double cell_;
  int nx_ = 0, ny_ = 0;
  std::vector<int> sum_;  // (ny + 1) x (nx + 1) summed-area table of the dilated cells
};

}  // namespace catoptric
