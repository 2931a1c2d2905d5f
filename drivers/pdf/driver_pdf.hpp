// PDF through Cairo (`pdf`, the default for .pdf): native cubic paths, flat fills of the planar
// subdivision (nonzero rule), phong colour fields as native PDF mesh shadings (Cairo 1.16
// writes ShadingType 7 tensor-product patches; no image is embedded), or an outlines-only
// preview (options.outlines). See docs/drivers.md.
#pragma once

#include "driver.hpp"

namespace catoptric::drivers {

void draw_pdf_cairo(ForestSource& source, const DriverOptions& options, OutputFile& out);

}  // namespace catoptric::drivers
