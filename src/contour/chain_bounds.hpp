// Interval enclosures of a forced ray chain over a box of the image plane: the bundle of mirror
// rays that leave the chain's last mirror, for every image point of the box at which the chain
// exists, and from it bounds on how far those rays pass from any other sphere. The bounds are
// conservative (core/interval.hpp rounds outwards); docs/region-culling.md proves each step.
//
// The chain is a reflection string S0 .. Sn (S0 first, Sn seen directly): the eye ray meets Sn,
// is reflected to S(n-1), ..., and leaves S0 as the bundle. An empty chain gives the eye rays.
// A candidate X is seen in S0 at image point p when the bundle's ray for p passes within r_X of
// X's centre: gap_X(p) = distance(ray half-line, c_X) - r_X < 0 (geometry-notes section 1).
//
// Two enclosures: the natural one (the chain evaluated in interval arithmetic over the box,
// valid on the part of the box where the chain exists), and the affine one (core/affine.hpp),
// tight to second order in the box size, which the cell search uses.
#pragma once

#include <vector>

#include "contour/reflection_field.hpp"
#include "core/affine.hpp"
#include "core/dual.hpp"
#include "core/interval.hpp"
#include "scene/camera.hpp"
#include "scene/scene.hpp"

namespace catoptric {

template <class N>
struct Bundle {
  V3<N> origin, dir;         // enclose every ray of the bundle (dir of unit length)
  bool exists = true;        // false: the chain misses at every point of the box
  bool everywhere = true;    // true: the chain exists at every point of the box
};
using RayBundle = Bundle<Interval>;

// The bundle of one cell in affine arithmetic (core/affine.hpp): every quantity keeps its
// first-order dependence on the position in the cell.
struct CellBundle {
  Bundle<Affine> affine;
  double hx = 0, hy = 0;  // the cell's half extents
};

// A cheaper, looser enclosure of a cell's bundle: every ray starts within `apex_radius` of
// `apex` and its direction lies within the angle `spread` of `axis` (unit). Sphere against cone
// costs a dozen flops where the affine gap costs hundreds; the cell search tries it first
// (docs/region-culling.md, "The cone test").
struct BundleCone {
  Vec3 apex{0.0}, axis{0.0};
  double apex_radius = 0, cos_spread = -1, sin_spread = 0;
  bool bounded = false;  // false: the directions may point anywhere (nothing is culled)
};

class ChainBounds {
 public:
  // `chain` in string order (S0 first); empty for the eye rays themselves.
  ChainBounds(const Scene& scene, const Camera& camera, std::vector<int> chain);

  // The bundle over the box [x0, x1] x [y0, y1]. Where the chain exists only on part of the
  // box, the bundle encloses the rays of that part.
  RayBundle bundle(double x0, double y0, double x1, double y1) const;
  CellBundle cell(double x0, double y0, double x1, double y1) const;

  // Encloses gap_X over the points of the bundle's box where the chain exists (lower bound
  // valid always; upper bound only meaningful when bundle.everywhere).
  Interval gap(const RayBundle& bundle, int sphere) const;
  // From the affine bundle: gap_X's range over the cell and, where the chain exists on the whole
  // cell, the band that holds its zero set: gap_X lies within r of its linear part l(p), so
  // gap_X = 0 only where |l(p)| <= r, a strip of half-width `strip` (image-plane units) about
  // the line l = 0.
  struct GapBounds {
    Interval value;
    double strip = HUGE_VAL;
    Affine form;  // gap_X as an affine form in the cell's coordinates (valid when strip is finite)
  };
  GapBounds gap(const CellBundle& cell, int sphere) const;

  BundleCone cone(const CellBundle& cell) const;
  // False only when no ray of the cone passes within the sphere: then gap_X > 0 on the cell.
  bool may_reach(const BundleCone& cone, int sphere) const;

  const std::vector<int>& chain() const { return chain_; }

 private:
  template <class N>
  Bundle<N> evaluate(const N& x, const N& y) const;

  const Scene& scene_;
  const Camera& camera_;
  std::vector<int> chain_;
};

}  // namespace catoptric
