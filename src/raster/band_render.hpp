// Streams the subdivision view of a forest as rows of linear RGB, band by band: the source is
// asked for the patches of one band of rows at a time, bands are rasterised on several threads,
// and finished rows are handed on in order. Memory is bounded by the band buffers (independent
// of the height), and the result does not depend on the thread count: band boundaries depend
// only on the width, and each band is computed by one thread alone. Writing a finished group
// of bands overlaps with rasterising the next group.
#pragma once

#include <functional>

#include "forest/forest_source.hpp"
#include "raster/coverage_raster.hpp"
#include "raster/pixel_render.hpp"

namespace catoptric::raster {

struct RasterJob {
  int width = 0, height = 0;
  DeviceMap map;
  forest::Colour background;
  int threads = 0;  // 0: all cores
  // Limb estimates in their one measured colour, not blended over their mirror's field
  // (BandRaster::blend_estimates; `draw --flat-estimates`).
  bool flat_estimates = false;
  bool progress = false;
};

// Receives rows [first_row, first_row + rows), rows * width * 3 linear doubles, top to bottom.
using RowsOut = std::function<void(int first_row, int rows, const double* rgb)>;

// Rows per band for a device `width` pixels wide: about 1 MiB of buffers per band, so that a
// band stays in a core's cache from its first patch to its encoding (measured on five-balls at
// 4096 x 4096: 8 MiB bands drew in 0.22 s, 2 MiB in 0.15 s, 1 MiB in 0.14 s, 0.5 MiB in
// 0.15 s, the band's fixed costs growing). Two bands per thread are under way at once.
int band_rows(int width);

void render_bands(forest::ForestSource& source, const RasterJob& job, const RowsOut& out);
// The same into a sink; a sink that splits its encoding (RowSink::splits) has it run on the
// rasterising threads, and only its writing in row order.
void render_bands(forest::ForestSource& source, const RasterJob& job, RowSink& sink);

// 0 -> hardware threads (at least 1); otherwise clamped to [1, 64].
int raster_threads(int requested);

}  // namespace catoptric::raster
