// A phong node's exact colour field as a PDF PostScript calculator function (FunctionType 4,
// PDF 32000-1 section 7.10.5): input the image-plane point (x, y), output r g b. The program
// is forest/shading_field.hpp written out for one node's chain: the eye ray, then per sphere
// of the chain the ray-sphere hit (the near root without cancellation; a miss takes the point
// of closest approach, so the field goes on continuously past the region), the normal, the
// mirror direction and the spec's phong terms, summed with the chain's weights folded into the
// constants, plus the escaping ray's background term below max_depth.
//
// Type 4 functions have no variables, only a stack: values live in stack slots, are read with
// `index` and dropped with `roll pop` (ps_stack.hpp). The stack never holds more than
// 40 + 3 x lights values (viewers allow 100).
#pragma once

#include <string>

#include "forest/forest.hpp"

namespace catoptric::drivers {

// The program text, "{ ... }". Needs forest.shading.
std::string ps_field_program(const forest::Forest& forest, uint32_t node);

// The largest stack depth the program reaches (for the test of the limit).
size_t ps_field_stack_depth(const forest::Forest& forest, uint32_t node);

}  // namespace catoptric::drivers
