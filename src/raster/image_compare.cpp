#include "raster/image_compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

namespace catoptric {

ImageDiff compare_images(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) throw std::invalid_argument("compare_images: sizes differ");
  ImageDiff d;
  d.pixels = long(a.width) * a.height;
  std::vector<double> worst(size_t(d.pixels));
  double sum = 0;
  long within = 0;
  for (long p = 0; p < d.pixels; ++p) {
    double w = 0;
    for (int c = 0; c < 3; ++c) {
      const double va = std::clamp(a.rgb[3 * p + c], 0.0, 1.0), vb = std::clamp(b.rgb[3 * p + c], 0.0, 1.0);
      const double e = std::fabs(va - vb);
      sum += e;
      w = std::max(w, e);
    }
    worst[p] = w;
    within += w <= 4.0 / 255 + 1e-12;
  }
  d.mean_abs = d.pixels ? sum / (3.0 * d.pixels) : 0;
  d.within_4 = d.pixels ? double(within) / d.pixels : 1;
  if (d.pixels) {
    d.max_abs = *std::max_element(worst.begin(), worst.end());
    const size_t k = size_t(0.99 * double(d.pixels - 1));
    std::nth_element(worst.begin(), worst.begin() + k, worst.end());
    d.p99 = worst[k];
  }
  return d;
}

std::string ImageDiff::summary() const {
  char buf[200];
  std::snprintf(buf, sizeof buf, "mean %.3f/255, 99%% within %.2f/255, %.2f%% of pixels within 4/255, max %.1f/255",
                mean_abs * 255, p99 * 255, within_4 * 100, max_abs * 255);
  return buf;
}

}  // namespace catoptric
