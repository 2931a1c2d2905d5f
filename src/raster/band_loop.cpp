#include "raster/band_loop.hpp"

#include <algorithm>
#include <vector>

#include "core/parallel_for.hpp"
#include "core/progress.hpp"

namespace catoptric {

void render_in_bands(int width, int height, int band_rows, int threads, bool progress,
                     const char* label, const BandRender& render, RowSink& sink) {
  band_rows = std::max(1, std::min(band_rows, height));
  const int bands = (height + band_rows - 1) / band_rows;
  const int workers = std::max(1, std::min(resolve_threads(threads), bands));
  // A batch of 2 bands per worker keeps both cores busy while rows leave in order.
  const int batch = 2 * workers;
  std::vector<std::vector<double>> out(batch, std::vector<double>(size_t(band_rows) * width * 3));
  Progress prog(label, double(height), progress);
  for (int first = 0; first < bands; first += batch) {
    const int count = std::min(batch, bands - first);
    parallel_for(size_t(count), workers, [&](size_t b) {
      const int y0 = (first + int(b)) * band_rows;
      render(y0, std::min(band_rows, height - y0), out[b].data());
    });
    for (int b = 0; b < count; ++b) {
      const int y0 = (first + b) * band_rows;
      const int rows = std::min(band_rows, height - y0);
      sink.rows(y0, rows, out[b].data());
      prog.update(double(y0 + rows));
    }
  }
  prog.finish();
}

}  // namespace catoptric
