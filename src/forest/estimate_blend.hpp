// A limb estimate (docs/ctm.md) painted over its mirror's colour field instead of flat: the
// estimate measured the mean colour `mean` over its piece and how much that differs from what
// the mirror's field showed there (`change`, the additive view's own colour), so the field's
// mean beneath is mean - change. A flat fill in `mean` matches at the build's size but shows as
// a square of one colour once the page is drawn larger; blended over the field, the field's
// shading goes on through the piece and only the measured difference is added.
//
// PDF and SVG have no additive blend, but multiply and screen are linear in the colour beneath:
// per channel, multiply by k = mean / beneath where the estimate darkens, screen with
// s = (mean - beneath) / (1 - beneath) where it brightens. Either maps the field's mean over the
// piece to `mean` exactly, and keeps its variation (scaled by k or 1 - s). Where the channel is
// unchanged the other operation leaves it alone (multiply by 1, screen with 0).
#pragma once

#include "forest/forest.hpp"

namespace catoptric::forest {

struct EstimateBlend {
  bool multiply = false, screen = false;  // which of the two fills are needed
  Colour multiply_by{1, 1, 1};            // per channel k (1 where not darkened)
  Colour screen_with{0, 0, 0};            // per channel s (0 where not brightened)
};

// The two fills for an estimate of mean colour `mean` and additive change `change` (channels
// in [0, 1]). A channel whose change is under `negligible` is left alone.
EstimateBlend estimate_blend(const Colour& mean, const Colour& change, double negligible = 1e-6);

// The channel value `beneath` after both fills (what a viewer computes), and a whole colour.
double apply_estimate_blend(const EstimateBlend& b, int channel, double beneath);
Colour apply_estimate_blend(const EstimateBlend& b, const Colour& beneath);

}  // namespace catoptric::forest
