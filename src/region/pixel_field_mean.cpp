#include "region/pixel_field_mean.hpp"

#include <algorithm>

namespace catoptric {
namespace {

// The point at offset (u, v) in (-1/2, 1/2)^2 from the centre of pixel (col, row).
Vec2 at(const PixelGrid& g, int col, int row, double u, double v) { return {g.x_at(col + u), g.y_at(row + v)}; }

// The mean of the field at the n x n cell centres of the pixel (those in the region, when one
// is given); false when it is defined at none of them.
bool lattice_mean(const FieldAt& field, const PixelGrid& g, int col, int row, int n, const RegionLocator* region,
                  Rgb& out) {
  Rgb sum(0.0), c;
  int used = 0;
  for (int b = 0; b < n; ++b)
    for (int a = 0; a < n; ++a) {
      const Vec2 p = at(g, col, row, (a + 0.5) / n - 0.5, (b + 0.5) / n - 0.5);
      if (region && !region->contains(p)) continue;
      if (field(p, c)) sum += c, ++used;
    }
  if (used == 0) return false;
  out = sum / double(used);
  return true;
}

}  // namespace

bool pixel_field_mean(const FieldAt& field, const PixelGrid& g, int col, int row, bool covered_whole,
                      const RegionLocator* region, Rgb& out) {
  if (!covered_whole && region) {
    if (lattice_mean(field, g, col, row, 4, region, out)) return true;
    // A sliver between the 4 x 4 points: the field at the centroid of its 8 x 8 points.
    Vec2 sum(0.0);
    int inside = 0;
    for (int b = 0; b < 8; ++b)
      for (int a = 0; a < 8; ++a) {
        const Vec2 p = at(g, col, row, (a + 0.5) / 8 - 0.5, (b + 0.5) / 8 - 0.5);
        if (region->contains(p)) sum += p, ++inside;
      }
    return inside > 0 && field(sum / double(inside), out);
  }
  Rgb c[4], lo(HUGE_VAL), hi(-HUGE_VAL), sum(0.0);
  int used = 0;
  for (int k = 0; k < 4; ++k) {
    if (!field(at(g, col, row, k & 1 ? 0.25 : -0.25, k & 2 ? 0.25 : -0.25), c[used])) continue;
    lo = glm::min(lo, c[used]), hi = glm::max(hi, c[used]), sum += c[used];
    ++used;
  }
  if (used == 4) {
    const Rgb spread = hi - lo;
    if (std::max({spread.x, spread.y, spread.z}) <= kFieldRefine) {
      out = 0.25 * sum;
      return true;
    }
  }
  // The field bends within the pixel, or is not defined at every point (a pixel counted whole
  // that the chain leaves: the region's polygon is within the tolerance of its true outline).
  return lattice_mean(field, g, col, row, 4, nullptr, out) || (used > 0 && (out = sum / double(used), true));
}

}  // namespace catoptric
