// Where a region crosses a pixel's sample rows, for the exact field of phong patches.
//
// The region's loops, flattened to the same polylines the coverage accumulator gets, are cut
// with the horizontal lines through the sample rows, kSampleSub per pixel row at
// y = row + (k + 0.5) / kSampleSub. Each crossing keeps its direction, so that a point's winding
// number is the sum of the directions of the crossings left of it on its row, and a point is
// inside where that is not 0 (the nonzero rule, as the coverage). A line's lower end counts, its
// upper end does not, so a polyline's vertex on a sample row is crossed once. A pixel's part
// of the region is then, on each sample row, a list of inside intervals with their exact ends:
// a band thinner than the spacing of sample points still has its pieces of the rows it
// crosses.
//
// Queries go left to right along each pixel row (the order in which the coverage accumulator's
// sweep visits cells), so each sample row keeps a cursor and its winding so far: a pixel costs
// the crossings passed since the last pixel. A query left of the previous one starts its row
// again.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "forest/forest.hpp"

namespace catoptric::raster {

inline constexpr int kSampleSub = 8;    // sample rows per pixel row
inline constexpr int kPiecesPerPx = 4;  // an inside interval is cut in pieces of at most 1/4 px
// pixel_mean's check on a wholly covered pixel: the largest difference, per channel, between
// the quarters' midpoint rule and the centre's value that its extrapolation takes.
inline constexpr double kFieldCheck = 1.5 / 255;

class SampleRows {
 public:
  // One inside interval [x0, x1] of sample row y (band-local device coordinates), x0 < x1.
  struct Piece {
    double y, x0, x1;
  };
  // Starts a region over `rows` pixel rows (band-local): no crossings.
  void begin(int rows);
  // Adds the lines pts[i] -> pts[i + 1] (band-local device coordinates); the loops they belong
  // to must be closed by all the lines added.
  void add_polyline(const std::vector<forest::Point>& pts);
  void add_line(forest::Point a, forest::Point b);
  // Sorts the crossings; call after the last add and before the first query.
  void finish();
  // The inside intervals of pixel (row, col), clipped to [col, col + 1], row by row, into
  // `out` (cleared first).
  void pieces(int row, int col, std::vector<Piece>& out);

 private:
  struct Crossing {
    int sample_row;
    double x;
    int dir;
  };
  int rows_ = 0;
  std::vector<Crossing> crossings_;
  std::vector<size_t> start_;   // per sample row, its first crossing (sorted), and one past
  std::vector<size_t> cursor_;  // per sample row, the next crossing to pass
  std::vector<int> winding_;    // per sample row, the winding left of the cursor
  std::vector<int> last_col_;   // per sample row, the last query's column
};

// The mean of a field `at(x, y)` (a forest::Colour at a band-local device point) over the part
// of pixel (row, col) whose sample rows' inside intervals are `pieces`.
// - A pixel wholly inside: the midpoint rule on its quarters is off by a third of its
//   difference from the centre's value for a quadratic field, which the extrapolation removes
//   (5 values, exact for quadratics); where that difference is above kFieldCheck the field is
//   not quadratic enough there, and the pixel is integrated as the others.
// - Otherwise each interval is cut into pieces of at most 1 / kPiecesPerPx px, each piece
//   weighted by its length at its midpoint: the rows' midpoint rule, with the region's extent
//   along each row exact (a limb's band thinner than a pixel, where the field falls off like a
//   square root, is sampled inside the band, not at the pixel's fixed points).
// - No interval (a sliver between sample rows): the field at the pixel centre.
template <class At>
forest::Colour pixel_mean(const std::vector<SampleRows::Piece>& pieces, int row, int col, At&& at) {
  if (pieces.empty()) return at(col + 0.5, row + 0.5);
  bool whole = pieces.size() == size_t(kSampleSub);
  for (const SampleRows::Piece& p : pieces) whole = whole && p.x0 == col && p.x1 == col + 1;
  if (whole) {
    forest::Colour quarters{0, 0, 0};
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j) {
        const forest::Colour v = at(col + 0.25 + 0.5 * j, row + 0.25 + 0.5 * k);
        quarters.r += 0.25 * v.r, quarters.g += 0.25 * v.g, quarters.b += 0.25 * v.b;
      }
    const forest::Colour centre = at(col + 0.5, row + 0.5);
    const double dr = quarters.r - centre.r, dg = quarters.g - centre.g, db = quarters.b - centre.b;
    if (std::max({std::abs(dr), std::abs(dg), std::abs(db)}) <= kFieldCheck)
      return {quarters.r + dr / 3, quarters.g + dg / 3, quarters.b + db / 3};
  }
  forest::Colour sum{0, 0, 0};
  double length = 0;
  for (const SampleRows::Piece& p : pieces) {
    const double len = p.x1 - p.x0;
    const int n = std::max(1, int(std::ceil(len * kPiecesPerPx - 1e-9)));
    const double h = len / n, w = 0.5 * h;
    for (int i = 0; i < n; ++i)
      for (double node : {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)}) {
        const forest::Colour v = at(p.x0 + (i + node) * h, p.y);
        sum.r += v.r * w, sum.g += v.g * w, sum.b += v.b * w;
      }
    length += len;
  }
  return {sum.r / length, sum.g / length, sum.b / length};  // (pieces are never empty intervals)
}

}  // namespace catoptric::raster
