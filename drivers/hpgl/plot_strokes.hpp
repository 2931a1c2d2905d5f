// The pen strokes of a plotter preview: the visible patch boundaries of the planar
// subdivision, each edge drawn once, with one pen per reflection level.
//
// Every visible edge borders at most two subdivision patches. Patches are walked deepest level
// first, so an edge between a reflection region and its parent gets the deeper pen. Each
// boundary cubic is flattened by raster/flatten.hpp (uniform parameter steps, so a curve and its
// reverse give the same points) to within `flatness` device units; a flattened segment is skipped
// when its ends and midpoint all lie within `merge_distance` of segments already drawn. This also
// removes a shared edge that the two neighbours split at different points. A limb estimate
// (forest-format.md) counts as part of its mirror's cell: same pen, and the chains between them
// are not drawn.
#pragma once

#include <cstdint>
#include <vector>

#include "forest/forest.hpp"
#include "common/vector_page.hpp"

namespace catoptric::drivers {

struct Stroke {
  int pen = 1;
  // Device points of the polyline (always filled). When `curves` is non-empty the stroke is
  // also exactly this chain of cubics (device coordinates), points[0] == curves[0].p[0].
  std::vector<forest::Point> points;
  std::vector<forest::Bezier> curves;
  void reverse();
};

struct StrokeOptions {
  double flatness = 0.5;        // max chord deviation, device units
  double merge_distance = 1.0;  // device units
  bool keep_curves = false;     // decide per cubic and keep the cubics (HP-GL/2 BZ)
  int pens = 8;                 // level l gets pen 1 + l % pens
};

// Visible edges as strokes, in patch order (deepest level first).
std::vector<Stroke> boundary_strokes(const forest::Forest& forest, const VectorPage& page,
                                     const StrokeOptions& options);

// Pen-up travel of drawing `strokes` in order, starting and ending at `home`.
double pen_up_travel(const std::vector<Stroke>& strokes, forest::Point home);

}  // namespace catoptric::drivers
