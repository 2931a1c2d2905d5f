#include "region/region_samples.hpp"

#include <algorithm>
#include <cmath>

namespace catoptric {

void region_sample_spans(const Region& region, const PixelGrid& grid, const PixelBox& box,
                         SampleSpans& spans) {
  if (box.empty()) {
    spans.assign(std::max(0, box.height()), {});
    return;
  }
  region_sample_spans(region.loops(), grid, box, spans);
}

void region_sample_spans(const std::vector<Polygon>& loops, const PixelGrid& grid, const PixelBox& box,
                         SampleSpans& spans) {
  spans.assign(std::max(0, box.height()), {});
  if (box.empty()) return;
  std::vector<std::vector<double>> xs(box.height());  // crossings per row, in column units
  for (const Polygon& loop : loops) {
    const size_t n = loop.size();
    for (size_t k = 0; k < n; ++k) {
      const Vec2& p = loop[k];
      const Vec2& q = loop[(k + 1) % n];
      const double rp = grid.row_of(p.y), rq = grid.row_of(q.y);
      if (rp == rq) continue;  // horizontal: no centre is crossed
      // Rows r whose centre r + 0.5 lies in [min, max): each crossing counted once per row.
      const double lo = std::min(rp, rq), hi = std::max(rp, rq);
      const int r0 = std::max(box.y0, int(std::ceil(lo - 0.5)));
      const int r1 = std::min(box.y1, int(std::ceil(hi - 0.5)));
      const double cp = grid.col_of(p.x), cq = grid.col_of(q.x);
      for (int r = r0; r < r1; ++r) {
        const double t = (r + 0.5 - rp) / (rq - rp);
        xs[r - box.y0].push_back(cp + t * (cq - cp));
      }
    }
  }
  for (int r = 0; r < box.height(); ++r) {
    std::vector<double>& x = xs[r];
    std::sort(x.begin(), x.end());
    for (size_t k = 0; k + 1 < x.size(); k += 2) {
      // Columns whose centre c + 0.5 lies in [x0, x1).
      const int c0 = std::max(box.x0, int(std::ceil(x[k] - 0.5)));
      const int c1 = std::min(box.x1, int(std::ceil(x[k + 1] - 0.5)));
      if (c1 > c0) spans[r].push_back({c0, c1});
    }
  }
}

}  // namespace catoptric
