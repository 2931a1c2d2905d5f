// PDF through Cairo (`pdf`, the default for .pdf): native cubic paths, whole regions in the
// painter's order (common/paint_plan.hpp), phong colour fields as function shadings whose
// PostScript calculator functions evaluate each node's exact field (added to Cairo's file with
// libqpdf, function_shadings.hpp; a small shape that one linear gradient fits gets that
// gradient), Coons meshes (ShadingType 7) only for forests without a shading model; no image
// is embedded. Or an outlines-only preview (options.outlines). See docs/drivers.md.
#pragma once

#include "driver.hpp"

namespace catoptric::drivers {

void draw_pdf_cairo(ForestSource& source, const DriverOptions& options, OutputFile& out);

}  // namespace catoptric::drivers
