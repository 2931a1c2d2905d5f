#include "import/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace catoptric::import {
namespace {
constexpr long kBits = 21;  // cells per axis up to 2^21, packed into one 64-bit key
constexpr long kMaxCells = (1L << kBits) - 1;
}  // namespace

CellGrid::CellGrid(std::vector<Vec3> points, double reach)
    : points_(std::move(points)), reach_(reach) {
  if (!(reach > 0) || !std::isfinite(reach))
    throw std::invalid_argument("CellGrid: reach must be > 0");
  Vec3 lo(0), hi(0);
  if (!points_.empty()) lo = hi = points_[0];
  for (const Vec3& p : points_) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  origin_ = lo;
  // Cells no smaller than the reach (so 3 x 3 x 3 cells hold every neighbour) and few enough
  // per axis for the packed key.
  const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  cell_ = std::max(reach, extent / double(kMaxCells - 2));
  std::vector<std::pair<std::uint64_t, int>> keyed(points_.size());
  for (size_t i = 0; i < points_.size(); ++i) {
    long ix, iy, iz;
    cell_of(points_[i], ix, iy, iz);
    keyed[i] = {key(ix, iy, iz), int(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  order_.resize(keyed.size());
  for (size_t k = 0; k < keyed.size(); ++k) {
    order_[k] = keyed[k].second;
    auto [it, fresh] = cells_.try_emplace(keyed[k].first, int(k), int(k) + 1);
    if (!fresh) it->second.second = int(k) + 1;
  }
}

std::uint64_t CellGrid::key(long ix, long iy, long iz) const {
  return (std::uint64_t(ix) << (2 * kBits)) | (std::uint64_t(iy) << kBits) | std::uint64_t(iz);
}

void CellGrid::cell_of(const Vec3& p, long& ix, long& iy, long& iz) const {
  // Clamped before the conversion: a far-off atom's cell number may not fit a long.
  auto idx = [&](double v, double o) {
    return long(std::clamp(std::floor((v - o) / cell_), 0.0, double(kMaxCells - 2))) + 1;
  };
  ix = idx(p.x, origin_.x);
  iy = idx(p.y, origin_.y);
  iz = idx(p.z, origin_.z);
}

void CellGrid::for_each_near(const Vec3& p, const std::function<void(int, double)>& fn) const {
  long cx, cy, cz;
  cell_of(p, cx, cy, cz);
  for (long dx = -1; dx <= 1; ++dx)
    for (long dy = -1; dy <= 1; ++dy)
      for (long dz = -1; dz <= 1; ++dz) {
        const auto it = cells_.find(key(cx + dx, cy + dy, cz + dz));
        if (it == cells_.end()) continue;
        for (int k = it->second.first; k < it->second.second; ++k) {
          const int j = order_[size_t(k)];
          const double d = length(points_[size_t(j)] - p);
          if (d <= reach_) fn(j, d);
        }
      }
}

void CellGrid::for_each_pair(const std::function<void(int, int, double)>& fn) const {
  for (size_t i = 0; i < points_.size(); ++i)
    for_each_near(points_[i], [&](int j, double d) {
      if (j > int(i)) fn(int(i), j, d);
    });
}

}  // namespace catoptric::import
