// Bands of output rows rendered on worker threads and handed to the sink top to bottom. Each
// band is computed independently (its own buffers), so the picture does not depend on the
// thread count, and memory is bounded by threads x band size at any raster size.
#pragma once

#include <functional>

#include "raster/pixel_render.hpp"

namespace catoptric {

// render(first_row, rows, rgb) fills rows * width * 3 linear doubles. Must be thread-safe.
using BandRender = std::function<void(int first_row, int rows, double* rgb)>;

void render_in_bands(int width, int height, int band_rows, int threads, bool progress,
                     const char* label, const BandRender& render, RowSink& sink);

}  // namespace catoptric
