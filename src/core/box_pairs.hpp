// Which boxes of a set meet: CGAL's box intersection (O(n log^d n + pairs)) instead of a test
// of every pair. Shared by the scene loader (spheres that may touch) and the region layer
// (outlines that may overlap).
#pragma once

#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace catoptric {

// A closed box [lo, hi] in D dimensions and the caller's number for it.
template <int D>
struct NumberedBox {
  double lo[D], hi[D];
  size_t id;
};

// The pairs (a, b), a < b, of the boxes' numbers whose closed boxes meet, sorted.
template <int D>
std::vector<std::pair<size_t, size_t>> meeting_boxes(const std::vector<NumberedBox<D>>& given) {
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, D, size_t>;
  std::vector<Box> boxes;
  boxes.reserve(given.size());
  for (const NumberedBox<D>& b : given) {
    double lo[D], hi[D];
    std::copy(b.lo, b.lo + D, lo), std::copy(b.hi, b.hi + D, hi);
    boxes.emplace_back(lo, hi, b.id);
  }
  std::vector<std::pair<size_t, size_t>> pairs;
  CGAL::box_self_intersection_d(
      boxes.begin(), boxes.end(),
      [&](const Box& a, const Box& b) {
        pairs.emplace_back(std::min(a.info(), b.info()), std::max(a.info(), b.info()));
      },
      std::ptrdiff_t(10), CGAL::Box_intersection_d::CLOSED);
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace catoptric
