// Sample grids for a leaf that is sampled again, twice as finely each time, that keep the samples
// already taken (limb_estimates). A centred m x m grid is not a subset of the centred 2m x 2m
// one, so refining it wastes the first m x m samples (a quarter of the 2m x 2m grid).
//
// Here every level's points are cells of the finest grid, F x F: a level-m stratum (a square of
// (F/m)^2 fine cells) takes the point of one of its four level-2m sub-strata, chosen by the
// parity of its index with a fixed 2 x 2 pattern, down to the finest level, whose points are its
// cells' centres. So level m's points are a subset of level 2m's, each lies in its own stratum
// (one point per stratum, as the centred grid), and, since the pattern takes each sub-stratum
// equally often where m is even, their mean offset from the strata's centres is zero on every
// level: a linear colour field is averaged exactly, as on the centred grid. The pattern is the
// one of the 24 that keeps the 4 x 4 and 8 x 8 points farthest apart (a rotated grid at 4 x 4,
// within 0.79 of a stratum's side, against 1 for the centred grid; docs/ctm.md, "Limb
// estimates"). An odd coarsest m cannot be balanced that way: it gets centred grids and nothing
// is kept.
#pragma once

namespace catoptric {

struct SamplePoint {
  double u = 0.5, v = 0.5;  // in the unit square
  int cell = -1;            // the point's cell of the finest grid, row-major; -1: not kept
};

class NestedSampleGrid {
 public:
  // Levels coarsest, 2 coarsest, then doubling while the last is at most most / 2 (the
  // refinement limb_estimates makes).
  NestedSampleGrid(int coarsest, int most) : coarsest_(coarsest < 1 ? 1 : coarsest) {
    finest_ = 2 * coarsest_;
    while (finest_ <= most / 2) finest_ *= 2;
    nested_ = coarsest_ % 2 == 0;
  }
  int coarsest() const { return coarsest_; }
  int finest() const { return finest_; }
  bool nested() const { return nested_; }

  // Point (i, j) of the m x m level (m = coarsest times a power of two up to finest).
  SamplePoint point(int m, int i, int j) const {
    if (!nested_ || m > finest_) return {(i + 0.5) / m, (j + 0.5) / m, -1};
    for (; m < finest_; m *= 2) {
      const Sub s = kPattern[(i & 1) + 2 * (j & 1)];
      i = 2 * i + s.x, j = 2 * j + s.y;
    }
    return {(i + 0.5) / finest_, (j + 0.5) / finest_, j * finest_ + i};
  }

 private:
  struct Sub {
    int x, y;
  };
  // The sub-stratum a stratum with index parities (i & 1, j & 1) takes: a bijection.
  static constexpr Sub kPattern[4] = {{1, 0}, {1, 1}, {0, 0}, {0, 1}};
  int coarsest_ = 1, finest_ = 2;
  bool nested_ = false;
};

}  // namespace catoptric
