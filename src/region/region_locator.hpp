// Many point-in-region queries against one Region without a polygon pass per query: the
// region's edges bucketed into horizontal strips, so a query looks only at the edges of its
// strip. Used where a cell is sampled at many points (the CTM's limb estimates).
#pragma once

#include <vector>

#include "core/loop_strips.hpp"
#include "region/region.hpp"

namespace catoptric {

class RegionLocator {
 public:
  // `strip`: the strips' height (image-plane units), about the spacing of the queries' rows.
  RegionLocator(const Region& region, double strip);
  // p lies in the region: the winding number of its loops about p is positive (as Region's own
  // fill rule). A point on an edge may fall either side.
  bool contains(Vec2 p) const;
  // Some edge of the region meets the closed box (touching counts). Where none does,
  // the box lies wholly inside the region or wholly outside it, as any one point of it does.
  bool meets_edges(const BBox2& box) const;

 private:
  LoopStrips strips_;  // horizontal edges too (they cross no row)
};

}  // namespace catoptric
