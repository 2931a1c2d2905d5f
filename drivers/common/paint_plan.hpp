// The painter's plan of the vector drivers (pdf, pdf-haru, svg): which shapes to fill, in which
// order, so that every boundary of the picture is anti-aliased by one fill only, against the
// colour that really lies beneath it (no conflation rings in viewers; docs/drivers.md).
//
// From a CTM forest (shared chains, an additive tree whose patches are the nodes' whole visible
// regions): one shape per node, its whole region, in level order, so a reflection is painted
// over its mirror and the boundary between them is drawn once, by the reflection. Where two
// cells meet that are not parent and child (siblings that hide each other, a reflection that
// reaches its mirror's limb), the boundary chain belongs to the later-painted cell's shape: the
// earlier neighbour's shape reaches under that cell by a lip (the chain replaced by its detour
// through the cell, common/chain_detour.hpp), and shapes in between that would paint along the
// chain stop short of it the same way.
//
// Other forests (hand-built ones whose additive view is not such a tree) get the per-cell plan:
// every subdivision patch alone, as before (neighbouring fills then conflate in most viewers).
#pragma once

#include <string>
#include <vector>

#include "forest/estimate_blend.hpp"
#include "forest/forest.hpp"

namespace catoptric::drivers {

// How the limb estimates of a forest with colour fields are painted (docs/drivers.md, "Limb
// estimates in vector files").
enum class EstimatePaint {
  kFlat,        // shapes of their own, filled with their measured colour (as the raster drivers)
  kOverMirror,  // blend fills (multiply, screen) over their mirror's field, which lies whole
                // beneath them: each is painted right after its mirror (pdf)
  kOpaque,      // filled with their mirror's field with the blend applied, which needs nothing
                // beneath (svg, pdf-haru): laid out as shapes of their own, as kFlat, where
                // their pieces are whole device pixels, else as kOverMirror
};

struct PaintShape {
  uint32_t node = 0;                               // the forest node it shows
  std::vector<std::vector<forest::Bezier>> loops;  // closed loops, nonzero rule
  forest::Colour colour;                           // the node's flat colour (painter plan), or the
                                                   // cell's constant (per-cell plan)
  // Per-cell plan only: the subdivision patch drawn (with its colour field). Painter plan:
  // null, and a phong node's field covers the whole shape (the driver paints it).
  const forest::Patch* cell = nullptr;
  // Painter plan: a limb estimate (forest-format.md), which a driver fills with `colour` even
  // in a phong forest, whose other shapes get their nodes' fields.
  bool flat = false;
  // Painter plan with fields: the estimate is painted with these two fills instead of in
  // `colour` (forest/estimate_blend.hpp). With PaintPlan::estimates_over_mirror, over its
  // mirror's field: it is painted right after its mirror, its cell counts as its mirror's for
  // the boundaries, and its shape takes its mirror's lips and stops. Else (EstimatePaint::kOpaque
  // with its pieces device pixels) it is a shape of its own, which its mirror leaves out, and the
  // driver fills it with its mirror's field with the fills applied.
  bool blend = false;
  forest::EstimateBlend blend_fills;
  // Painter plan: the level among whose shapes it is painted (a limb estimate with fields: its
  // mirror's, right after the mirror; else its node's).
  uint32_t paint_level = 0;
};

struct PaintPlan {
  bool painter = false;        // the painter's plan; false: the per-cell plan
  bool phong = false;          // painter's plan with colour fields: the driver paints each
                               // shape with its node's whole field
  std::string why_per_cell;    // why the forest got the per-cell plan
  bool estimates_over_mirror = false;  // blended estimates painted over their mirrors' shapes
  size_t lips = 0, stops = 0;  // chains replaced by their detour: under a later cell / short of it
  size_t missing_detours = 0;  // chains that needed a detour and have none (vertical chains)
  size_t irregular = 0;        // chains not used once from each side (degenerate spikes)
  // Chains of an additive patch that no cell of its subtree uses: where a reflection's outline
  // meets its mirror's, the cells' polygons may run on a grid point apart from the region's.
  size_t unmatched = 0;
  std::vector<PaintShape> shapes;
};

// `whole_fields`: the driver can paint a phong node's colour field over the node's whole shape
// (the field beyond the node's own cells: under its reflections and in lips). Without it a
// forest with colour meshes gets the per-cell plan.
// `estimates` (with whole fields): how limb estimates are painted (EstimatePaint, above).
// `device_pixel`: the side of a device pixel in image-plane units (1 / the page's scale), or 0
// when not known: where the limb estimates' pieces are whole device pixels, they get no lips
// between them and their mirrors leave them out whole (docs/drivers.md, "Lips through
// estimate pieces").
PaintPlan paint_plan(const forest::Forest& forest, bool whole_fields = false,
                     EstimatePaint estimates = EstimatePaint::kFlat, double device_pixel = 0);

// How many device pixels across a limb estimate's piece is, where that is a whole number (the
// pieces' widths at their 90th percentile, within 2 %); 0 where it is not, where the device
// pixel is not known (0) or where the forest has no estimates.
int estimate_pixel_ratio(const forest::Forest& forest, double device_pixel);

// One line on stderr (--progress): the plan, its lips and stops, or why it is per cell.
void report_plan(const PaintPlan& plan);

}  // namespace catoptric::drivers
