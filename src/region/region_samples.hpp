// Point sampling of a Region: which sample centres of a pixel grid lie inside it. The z-buffer
// (mzm) is point sampled, so it needs the region as spans of samples rather than the exact
// area coverage the painter's method uses (region_coverage.hpp).
#pragma once

#include <utility>
#include <vector>

#include "region/region.hpp"
#include "region/region_coverage.hpp"
#include "scene/camera.hpp"

namespace catoptric {

// spans[r - box.y0] lists half-open column ranges [c0, c1) of row r whose sample centres
// (grid.x_at(c), grid.y_at(r)) are inside the region's loops by the even-odd rule (so holes
// are holes), clipped to `box`. A centre exactly on an edge belongs to the region on the side
// of larger column / row (the usual top-left style rule), so regions sharing an edge never
// both claim a sample.
using SampleSpans = std::vector<std::vector<std::pair<int, int>>>;
void region_sample_spans(const Region& region, const PixelGrid& grid, const PixelBox& box,
                         SampleSpans& spans);
// The same from the region's loops (Region::loops()), for callers that sample one region often.
void region_sample_spans(const std::vector<Polygon>& loops, const PixelGrid& grid, const PixelBox& box,
                         SampleSpans& spans);

}  // namespace catoptric
