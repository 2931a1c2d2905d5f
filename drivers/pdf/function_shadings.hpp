// Exact phong fields in the pdf driver's file: Cairo cannot write a function-based shading
// (ShadingType 1) with a PostScript calculator function, so the driver fills each phong shape
// with a placeholder pattern and this pass, with qpdf's library, swaps each placeholder's
// shading for the node's ShadingType 1 shading over the shape's box, its Function the node's
// field program (ps_field.hpp), and gives each pattern a graphics state asking for colour within
// kShadingSmoothness. One function object per node; everything else in Cairo's file
// stays as Cairo wrote it (qpdf rewrites it with object streams and compressed streams).
#pragma once

#include <string>
#include <vector>

#include "common/vector_page.hpp"
#include "forest/forest.hpp"

namespace catoptric::drivers {

// The smoothness (PDF's /SM) each shading pattern asks of the viewer: see the .cpp.
inline constexpr double kShadingSmoothness = 0.004;

// One phong fill, in the order Cairo's page content uses the placeholders.
struct FieldFill {
  uint32_t node = 0;
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;  // the shading's domain: the shape's box, image plane
};

// Cairo's PDF with its pattern fills replaced, in content order, by `fills`. Throws
// std::runtime_error if the page does not use exactly that many pattern fills.
std::string add_function_shadings(const std::string& cairo_pdf, const forest::Forest& forest,
                                  const std::vector<FieldFill>& fills, const VectorPage& page);

}  // namespace catoptric::drivers
