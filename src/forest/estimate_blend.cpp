#include "forest/estimate_blend.hpp"

#include <algorithm>

namespace catoptric::forest {

EstimateBlend estimate_blend(const Colour& mean, const Colour& change, double negligible) {
  EstimateBlend b;
  for (int i = 0; i < 3; ++i) {
    // Drivers clamp colours to [0, 1], so the field beneath and the target are clamped too.
    const double target = std::clamp(channel(mean, i), 0.0, 1.0);
    const double beneath = std::clamp(channel(mean, i) - channel(change, i), 0.0, 1.0);
    if (target < beneath - negligible) {
      channel(b.multiply_by, i) = target / beneath;  // beneath > target >= 0
      b.multiply = true;
    } else if (target > beneath + negligible) {
      channel(b.screen_with, i) = (target - beneath) / (1 - beneath);  // beneath < target <= 1
      b.screen = true;
    }
  }
  return b;
}

double apply_estimate_blend(const EstimateBlend& b, int i, double beneath) {
  double v = beneath;
  if (b.multiply) v *= channel(b.multiply_by, i);
  if (b.screen) v = 1 - (1 - v) * (1 - channel(b.screen_with, i));
  return v;
}

Colour apply_estimate_blend(const EstimateBlend& b, const Colour& c) {
  return {apply_estimate_blend(b, 0, c.r), apply_estimate_blend(b, 1, c.g),
          apply_estimate_blend(b, 2, c.b)};
}

}  // namespace catoptric::forest
