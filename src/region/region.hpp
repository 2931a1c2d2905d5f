// Planar regions bounded by polygons, with exact Boolean operations.
//
// Coordinates are image-plane points snapped to a fixed-point grid of 2^-40 of the image height
// (about 1e-12), and the Boolean operations are Clipper's (libpolyclipping), which are exact on
// that integer grid: no cracks, no slivers from round-off, no failures on tangencies, and no
// growth of the numbers with depth. CGAL's exact Boolean operations were measured at ~5 ms per
// operation on 300-vertex polygons against Clipper's ~0.05 ms (docs/ctm.md); CGAL remains the
// oracle in tests/region/region_test.cpp.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/vec.hpp"

namespace catoptric {

// Maps image-plane coordinates to the fixed-point grid and back.
struct Grid {
  double unit;  // image-plane length of one grid step
  explicit Grid(double image_half_height) : unit(2.0 * image_half_height / 1099511627776.0) {}
  int64_t to_fixed(double v) const { return int64_t(std::llround(v / unit)); }
  double to_plane(int64_t v) const { return double(v) * unit; }
};

using Polygon = std::vector<Vec2>;  // a closed loop, last point not repeated

struct BBox2 {
  double x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  bool empty() const { return x1 < x0 || y1 < y0; }
  double area() const { return empty() ? 0.0 : (x1 - x0) * (y1 - y0); }
  bool overlaps(const BBox2& o) const {
    return !empty() && !o.empty() && x0 <= o.x1 && o.x0 <= x1 && y0 <= o.y1 && o.y0 <= y1;
  }
};

class Region {
 public:
  Region();
  explicit Region(const Grid& grid);
  ~Region();
  Region(const Region&);
  Region& operator=(const Region&);
  Region(Region&&) noexcept;
  Region& operator=(Region&&) noexcept;

  // A region from loops filled with the even-odd rule (so nested loops make holes whatever
  // their orientation).
  static Region from_loops(const Grid& grid, const std::vector<Polygon>& loops);
  // A region from oriented loops (the region on each loop's left: outer loops counter-clockwise,
  // holes clockwise), filled where the winding number is positive: a loop traced twice or two
  // overlapping pieces of one region add up instead of cancelling.
  static Region from_oriented_loops(const Grid& grid, const std::vector<Polygon>& loops);
  static Region rectangle(const Grid& grid, double x0, double y0, double x1, double y1);

  Region intersect(const Region& other) const;
  Region subtract(const Region& other) const;
  Region unite(const Region& other) const;
  // This minus the union of `others`, in one pass (null entries are skipped).
  Region subtract_all(const std::vector<const Region*>& others) const;

  // The region without its slivers: loops (strictly simple, so loops touching at a vertex
  // count apart) whose width 2 |area| / perimeter is below `min_width`. A thin outer loop goes
  // (with anything inside it), a thin hole is filled. Slivers come from two approximations of
  // one curve crossing each other; they are far thinner than anything the output can show.
  Region without_slivers(double min_width) const;

  bool empty() const;
  // p lies in the region or on its boundary (on the fixed-point grid).
  bool contains(Vec2 p) const;
  double area() const;  // image-plane units squared
  BBox2 bbox() const;
  size_t vertex_count() const;

  // Connected pieces: each an outer loop with the holes directly inside it.
  std::vector<Region> components() const;
  // Loops in image-plane coordinates: outer loops counter-clockwise, holes clockwise.
  std::vector<Polygon> loops() const;
  // A point well inside the region (on the widest horizontal chord among a few scanlines),
  // for sampling which of two overlapping reflections is in front. Region must be non-empty.
  Vec2 interior_point() const;

  const Grid& grid() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace catoptric
