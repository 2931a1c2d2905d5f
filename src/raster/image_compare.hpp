// Per-channel differences between two renders of the same size, as the accuracy bars are
// stated: mean absolute difference, and the fraction of pixels within a bound.
#pragma once

#include <string>

#include "raster/pixel_render.hpp"

namespace catoptric {

struct ImageDiff {
  double mean_abs = 0;      // over all pixels and channels, values clamped to [0, 1] first
  double max_abs = 0;
  double p99 = 0;           // 99th percentile of each pixel's largest channel difference
  double within_4 = 0;      // fraction of pixels whose channels are all within 4/255
  long pixels = 0;
  // "mean 0.31/255, 99% within 2.1/255, 99.8% of pixels within 4/255, max 120/255"
  std::string summary() const;
  // The accuracy bar of the CTM issue: mean <= 1/255 and 99% of pixels within 4/255.
  bool meets_bar() const { return mean_abs <= 1.0 / 255 && within_4 >= 0.99; }
};

ImageDiff compare_images(const Image& a, const Image& b);

}  // namespace catoptric
