// PDF through libharu (`pdf-haru`): a lean direct writer with all streams compressed. Flat
// fills of the planar subdivision (nonzero rule) or outlines (options.outlines). libharu 2.3
// has no smooth shadings, so phong colour fields are cut into flat-coloured Coons pieces
// (svg/coons_pieces.hpp) within kPieceColourTolerance (1/255) per channel. Exact curves.
#pragma once

#include "driver.hpp"

namespace catoptric::drivers {

void draw_pdf_haru(ForestSource& source, const DriverOptions& options, OutputFile& out);

}  // namespace catoptric::drivers
