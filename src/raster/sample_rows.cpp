#include "raster/sample_rows.hpp"

#include <algorithm>
#include <climits>
#include <cmath>

namespace catoptric::raster {

void SampleRows::begin(int rows) {
  rows_ = rows;
  crossings_.clear();
}

void SampleRows::add_line(forest::Point a, forest::Point b) {
  // Horizontal lines cross no sample row; lines with a coordinate that is not finite (a forest
  // file's garbage, which the coverage accumulator also drops) none either.
  if (a.y == b.y || !std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y)) return;
  const int dir = b.y > a.y ? 1 : -1;
  const double lo = std::min(a.y, b.y), hi = std::max(a.y, b.y);
  // Sample rows s with lo <= (s + 0.5) / kSampleSub < hi, within the band.
  const double total = double(rows_) * kSampleSub;
  const double s_lo = std::max(std::ceil(lo * kSampleSub - 0.5), 0.0);
  const double s_hi = std::min(std::ceil(hi * kSampleSub - 0.5) - 1, total - 1);
  if (!(s_lo <= s_hi)) return;
  const double slope = (b.x - a.x) / (b.y - a.y);
  for (int s = int(s_lo); s <= int(s_hi); ++s) {
    const double y = (s + 0.5) / kSampleSub, x = a.x + (y - a.y) * slope;
    if (std::isfinite(x)) crossings_.push_back({s, x, dir});
  }
}

void SampleRows::add_polyline(const std::vector<forest::Point>& pts) {
  for (size_t i = 0; i + 1 < pts.size(); ++i) add_line(pts[i], pts[i + 1]);
}

void SampleRows::finish() {
  std::sort(crossings_.begin(), crossings_.end(), [](const Crossing& p, const Crossing& q) {
    return p.sample_row != q.sample_row ? p.sample_row < q.sample_row : p.x < q.x;
  });
  const int total = rows_ * kSampleSub;
  start_.assign(size_t(total) + 1, 0);
  for (const Crossing& c : crossings_) ++start_[size_t(c.sample_row) + 1];
  for (int s = 0; s < total; ++s) start_[s + 1] += start_[s];
  cursor_.assign(start_.begin(), start_.end() - 1);
  winding_.assign(size_t(total), 0);
  last_col_.assign(size_t(total), INT_MIN);
}

void SampleRows::pieces(int row, int col, std::vector<Piece>& out) {
  out.clear();
  if (row < 0 || row >= rows_) return;
  const double left = col, right = col + 1.0;
  for (int k = 0; k < kSampleSub; ++k) {
    const size_t s = size_t(row) * kSampleSub + k;
    const double y = row + (k + 0.5) / kSampleSub;
    if (col < last_col_[s]) cursor_[s] = start_[s], winding_[s] = 0;  // back to the row's start
    last_col_[s] = col;
    size_t& i = cursor_[s];
    int& w = winding_[s];
    while (i < start_[s + 1] && crossings_[i].x <= left) w += crossings_[i++].dir;
    double from = left;
    while (i < start_[s + 1] && crossings_[i].x < right) {
      const double x = crossings_[i].x;
      const int before = w;
      w += crossings_[i++].dir;
      if (before != 0 && w == 0 && x > from) out.push_back({y, from, x});
      if (before == 0 && w != 0) from = x;
    }
    if (w != 0 && right > from) out.push_back({y, from, right});
  }
}

}  // namespace catoptric::raster
