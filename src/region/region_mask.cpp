#include "region/region_mask.hpp"

#include <algorithm>
#include <cmath>

namespace catoptric {

namespace {

// The cell index of x (cell units, either axis), clamped to [0, n - 1] before the conversion.
int cell_index(double x, int n) {
  if (!(x >= 0)) return 0;
  if (x >= n) return n - 1;
  return int(x);
}

// Sorts and merges spans that overlap or touch.
void merge_spans(std::vector<std::pair<int, int>>& s) {
  std::sort(s.begin(), s.end());
  size_t k = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    if (k > 0 && s[i].first <= s[k - 1].second + 1)
      s[k - 1].second = std::max(s[k - 1].second, s[i].second);
    else
      s[k++] = s[i];
  }
  s.resize(k);
}

}  // namespace

RegionMask::RegionMask(const Region& region, const Box2& box, double cell) : box_(box), cell_(cell) {
  nx_ = std::max(1, int(std::ceil((box.hi.x - box.lo.x) / cell)));
  ny_ = std::max(1, int(std::ceil((box.hi.y - box.lo.y) / cell)));
  // Per row, the cells the region meets: those its edges pass through, and those whose centre
  // line (y = r + 1/2) lies inside it (even-odd: the region's loops do not overlap). A cell the
  // region meets has an edge in it or lies wholly inside, and then its centre line is inside.
  std::vector<std::vector<std::pair<int, int>>> touched(static_cast<size_t>(ny_));
  std::vector<std::vector<double>> crossings(static_cast<size_t>(ny_));
  for (const Polygon& loop : region.loops()) {
    for (size_t i = 0; i < loop.size(); ++i) {
      const Vec2 a = loop[i], b = loop[(i + 1) % loop.size()];
      const double x0 = (a.x - box.lo.x) / cell, y0 = (a.y - box.lo.y) / cell;
      const double x1 = (b.x - box.lo.x) / cell, y1 = (b.y - box.lo.y) / cell;
      const double ylo = std::min(y0, y1), yhi = std::max(y0, y1);
      if (!(yhi >= 0) || !(ylo < ny_)) continue;  // rows beyond the box are not asked about
      const int r0 = std::max(0, int(std::floor(ylo))), r1 = std::min(ny_ - 1, int(std::floor(yhi)));
      const double slope = y1 != y0 ? (x1 - x0) / (y1 - y0) : 0;
      for (int r = r0; r <= r1; ++r) {
        double xa = x0, xb = x1;
        if (y1 != y0) {
          xa = x0 + (std::max(ylo, double(r)) - y0) * slope;
          xb = x0 + (std::min(yhi, double(r + 1)) - y0) * slope;
        }
        touched[size_t(r)].push_back({cell_index(std::min(xa, xb), nx_), cell_index(std::max(xa, xb), nx_)});
        const double yc = r + 0.5;
        if ((y0 <= yc) != (y1 <= yc)) crossings[size_t(r)].push_back(x0 + (yc - y0) * slope);
      }
    }
  }
  for (int r = 0; r < ny_; ++r) {
    std::vector<double>& c = crossings[size_t(r)];
    std::sort(c.begin(), c.end());
    for (size_t k = 0; k < c.size(); k += 2) {
      // An odd count (rounding at a vertex on the line) runs to the row's end: conservative.
      const int hi = k + 1 < c.size() ? cell_index(c[k + 1], nx_) : nx_ - 1;
      touched[size_t(r)].push_back({cell_index(c[k], nx_), hi});
    }
  }
  // Dilated by one cell (an edge that only grazes a cell may be placed in its neighbour by
  // rounding), merged per row.
  row_begin_.assign(size_t(ny_) + 1, 0);
  std::vector<std::pair<int, int>> row;
  for (int r = 0; r < ny_; ++r) {
    row.clear();
    for (int rr = std::max(0, r - 1); rr <= std::min(ny_ - 1, r + 1); ++rr)
      for (const auto& [c0, c1] : touched[size_t(rr)]) row.push_back({std::max(0, c0 - 1), std::min(nx_ - 1, c1 + 1)});
    merge_spans(row);
    spans_.insert(spans_.end(), row.begin(), row.end());
    row_begin_[size_t(r) + 1] = spans_.size();
  }
  bx_ = (nx_ + kBlock - 1) / kBlock, by_ = (ny_ + kBlock - 1) / kBlock;
  std::vector<char> on(size_t(bx_) * by_, 0);
  for (int r = 0; r < ny_; ++r)
    for (size_t k = row_begin_[size_t(r)]; k < row_begin_[size_t(r) + 1]; ++k)
      for (int b = spans_[k].first / kBlock; b <= spans_[k].second / kBlock; ++b) on[size_t(r / kBlock) * bx_ + b] = 1;
  block_sum_.assign(size_t(bx_ + 1) * (by_ + 1), 0);
  for (int r = 0; r < by_; ++r)
    for (int c = 0; c < bx_; ++c)
      block_sum_[size_t(r + 1) * (bx_ + 1) + c + 1] = on[size_t(r) * bx_ + c] + block_sum_[size_t(r) * (bx_ + 1) + c + 1] +
                                                       block_sum_[size_t(r + 1) * (bx_ + 1) + c] -
                                                       block_sum_[size_t(r) * (bx_ + 1) + c];
}

bool RegionMask::row_meets(int r, int c0, int c1) const {
  const auto begin = spans_.begin() + long(row_begin_[size_t(r)]), end = spans_.begin() + long(row_begin_[size_t(r) + 1]);
  // The first span ending at or after c0 meets [c0, c1] if it starts by c1.
  const auto it = std::lower_bound(begin, end, c0, [](const std::pair<int, int>& s, int c) { return s.second < c; });
  return it != end && it->first <= c1;
}

bool RegionMask::blocks_meet(int r0, int c0, int r1, int c1) const {
  const int b0 = c0 / kBlock, b1 = c1 / kBlock, q0 = r0 / kBlock, q1 = r1 / kBlock;
  const auto at = [&](int r, int c) { return block_sum_[size_t(r) * (bx_ + 1) + c]; };
  return at(q1 + 1, b1 + 1) - at(q0, b1 + 1) - at(q1 + 1, b0) + at(q0, b0) > 0;
}

bool RegionMask::may_meet(double x0, double y0, double x1, double y1) const {
  // The region lies in the box: a box wholly outside it misses the region.
  if (x1 < box_.lo.x || x0 > box_.hi.x || y1 < box_.lo.y || y0 > box_.hi.y) return false;
  const int c0 = cell_index(std::floor((x0 - box_.lo.x) / cell_), nx_), c1 = cell_index(std::floor((x1 - box_.lo.x) / cell_), nx_);
  const int r0 = cell_index(std::floor((y0 - box_.lo.y) / cell_), ny_), r1 = cell_index(std::floor((y1 - box_.lo.y) / cell_), ny_);
  if (r1 - r0 >= kExactRows) return blocks_meet(r0, c0, r1, c1);
  for (int r = r0; r <= r1; ++r)
    if (row_meets(r, c0, c1)) return true;
  return false;
}

}  // namespace catoptric
