// The colour a raster method gives a pixel of a region with a smooth colour field (phong).
//
// A pixel's exact value is the field's mean over the part of the pixel the region covers. The
// field at the pixel's centre is not that mean where the field bends within the pixel: near a
// sphere's limb, where a phong field falls off like a square root, and at a highlight narrower
// than the pixel (3AL1 at depth 0, 400 x 255: 96.4% of mpa's pixels within 4/255 of rt --spp 16
// with the centre's colour; a single pixel off by 53/255 where a highlight lies in it). The
// CTM's raster takes the field at the centroids of mesh pieces of at most half a pixel
// (docs/drivers.md); mpa and spa take the mean from here:
//
// - a pixel covered whole: the mean of the field at the 2 x 2 points (+-1/4, +-1/4) of the
//   pixel; where those differ by more than kFieldRefine in a channel, the mean at the 4 x 4
//   cell centres instead (the field bends within the pixel: its mean needs finer points);
// - a pixel covered in part: the mean at the 4 x 4 cell centres that lie in the region (tested
//   with the region's own polygon), or where none does (a sliver), the field at the centroid of
//   the region's points among the 8 x 8 cell centres.
//
// Tolerance: the refinement test is a heuristic, not a bound: a feature of the field narrower
// than a quarter pixel that no 2 x 2 point sees is missed or averaged at one point's weight. The
// 4 x 4 mean is the midpoint rule on quarter-pixel cells (second order in 1/4 px; on a square
// root rising across the pixel, 1.5/255 of its range). In a partly covered pixel the points
// inside are within 1/8 px of the part's own cells' centres, so the mean is off by at most the
// field's change over 1/8 px (tests/region/pixel_field_mean_test.cpp).
#pragma once

#include <functional>

#include "core/vec.hpp"
#include "region/region_locator.hpp"
#include "scene/camera.hpp"

namespace catoptric {

inline constexpr double kFieldRefine = 1.0 / 255;

// The field at an image-plane point; false where it is not defined (the chain misses).
using FieldAt = std::function<bool(Vec2 p, Rgb& colour)>;

// The field's mean over the part of pixel (col, row) in the region. `region` may be null when
// the pixel is covered whole. False when the field is defined at none of the points tried (the
// caller keeps its own rule).
bool pixel_field_mean(const FieldAt& field, const PixelGrid& pixels, int col, int row, bool covered_whole,
                      const RegionLocator* region, Rgb& out);

}  // namespace catoptric
