// Hatch fills for plotters: parallel lines at 45 degrees clipped to a patch (nonzero rule on
// its flattened boundary), spaced by the patch's grey level (darker = denser).
#pragma once

#include <vector>

#include "forest/forest.hpp"
#include "common/vector_page.hpp"

namespace catoptric::drivers {

struct HatchLine {
  forest::Point a, b;  // device units
};

// Hatch spacing in device units for a colour: from `dense` (black) to 5 * dense (grey 0.8);
// 0 (no hatch) for lighter colours.
double hatch_spacing(const forest::Colour& c, double dense);

// Lines of the given spacing at 45 degrees inside the patch (device units), flattened to
// `flatness`. Lines are clipped exactly against the flattened boundary.
void hatch_patch(const forest::Patch& patch, const VectorPage& page, double spacing,
                 double flatness, std::vector<HatchLine>& out);

}  // namespace catoptric::drivers
