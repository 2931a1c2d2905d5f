// A uniform cell list over points: neighbour queries in O(1) per point for the densities of
// molecules, so that bonding and contact checks stay linear in the number of atoms.
#pragma once

#include <cstdint>
#include <functional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/vec.hpp"

namespace catoptric::import {

class CellGrid {
 public:
  // `reach` is the largest distance queries will ask about (> 0).
  CellGrid(std::vector<Vec3> points, double reach);

  // Calls fn(i, j, distance) once for every pair i < j with distance <= reach.
  void for_each_pair(const std::function<void(int, int, double)>& fn) const;
  // Calls fn(i, distance) for every point within `reach` of p.
  void for_each_near(const Vec3& p, const std::function<void(int, double)>& fn) const;

  double reach() const { return reach_; }

 private:
  std::uint64_t key(long ix, long iy, long iz) const;
  void cell_of(const Vec3& p, long& ix, long& iy, long& iz) const;

  std::vector<Vec3> points_;
  double reach_, cell_;
  Vec3 origin_;
  // Points sorted by cell; each occupied cell maps to its range [first, last) in `order_`.
  std::vector<int> order_;
  std::unordered_map<std::uint64_t, std::pair<int, int>> cells_;
};

}  // namespace catoptric::import
