#include "methods/spa/spa_edges.hpp"

#include <algorithm>

namespace catoptric {

RowEdges::RowEdges(const Region& region, const PixelGrid& grid) {
  for (const Polygon& loop : region.loops()) {
    const size_t n = loop.size();
    for (size_t k = 0; k < n; ++k) {
      const Vec2& p = loop[k];
      const Vec2& q = loop[(k + 1) % n];
      const forest::Point a{grid.col_of(p.x), grid.row_of(p.y)},
          b{grid.col_of(q.x), grid.row_of(q.y)};
      if (a.y == b.y) continue;  // horizontal edges carry no signed area
      edges_.push_back({a, b, std::min(a.y, b.y), std::max(a.y, b.y)});
    }
  }
  std::sort(edges_.begin(), edges_.end(),
            [](const Edge& e, const Edge& f) { return e.top < f.top; });
  edges_.shrink_to_fit();
}

void RowEdges::add_band(raster::CoverageAccumulator& acc, int first_row) {
  const double y0 = first_row, y1 = double(first_row) + acc.rows();
  while (next_ < edges_.size() && edges_[next_].top < y1) active_.push_back(edges_[next_++]);
  for (size_t k = 0; k < active_.size();) {
    const Edge& e = active_[k];
    if (e.bottom <= y0) {  // ended above this band, so above every later one
      active_[k] = active_.back();
      active_.pop_back();
      continue;
    }
    acc.line({e.a.x, e.a.y - y0}, {e.b.x, e.b.y - y0});
    ++k;
  }
  if (next_ == edges_.size() && !edges_.empty() && active_.empty()) edges_ = {}, next_ = 0;
}

}  // namespace catoptric
