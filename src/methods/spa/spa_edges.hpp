// A region's polygon edges as a scan-line edge table, for the scan-plane method (spa): the
// edges sorted by their top, an active list of those crossing the current band of rows, and
// each band's coverage from only those edges. This is the scan-line coherence of the thesis's
// chapter 7 applied to exact area coverage: a band costs the edges that cross it, not the
// whole polygon (region_coverage() re-clips every loop for each box it is asked about).
#pragma once

#include <cstddef>
#include <vector>

#include "region/region.hpp"
#include "forest/forest.hpp"
#include "raster/coverage_raster.hpp"
#include "scene/camera.hpp"

namespace catoptric {

class RowEdges {
 public:
  RowEdges() = default;
  // The region's loops in continuous pixel coordinates of `grid` (rows grow downwards).
  RowEdges(const Region& region, const PixelGrid& grid);

  // Adds to `acc` (whose row 0 is device row `first_row`) every edge crossing the band
  // [first_row, first_row + acc.rows()). Bands must be asked for top to bottom: edges that
  // end above the band are dropped for good.
  void add_band(raster::CoverageAccumulator& acc, int first_row);

  // Edges not yet dropped (each edge starts at one polygon vertex).
  size_t vertex_count() const { return edges_.size() - next_ + active_.size(); }

 private:
  struct Edge {
    forest::Point a, b;  // pixel coordinates, a.y < b.y is not assumed (orientation matters)
    double top, bottom;  // min and max of a.y, b.y
  };
  std::vector<Edge> edges_;   // sorted by top
  size_t next_ = 0;           // edges_[next_ ..] have not reached a band yet
  std::vector<Edge> active_;  // edges that reached a band and have not ended above one
};

}  // namespace catoptric
