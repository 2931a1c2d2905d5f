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
  // Two bands per worker under way keep both cores busy while rows leave in order.
  const size_t in_flight = size_t(workers == 1 ? 1 : 2 * workers);
  struct Slot {
    std::vector<double> rgb;
    std::vector<unsigned char> bytes;
  };
  std::vector<Slot> slots(in_flight);
  const bool split = sink.splits();
  auto rows_of = [&](size_t band) { return std::min(band_rows, height - int(band) * band_rows); };
  Progress prog(label, double(height), progress);
  ordered_pipeline(
      size_t(bands), workers, in_flight, [](size_t, size_t) {},
      [&](size_t band, size_t k) {
        Slot& s = slots[k];
        s.rgb.resize(size_t(band_rows) * width * 3);
        render(int(band) * band_rows, rows_of(band), s.rgb.data());
        if (split) sink.encode(int(band) * band_rows, rows_of(band), s.rgb.data(), s.bytes);
      },
      [&](size_t band, size_t k) {
        const int y0 = int(band) * band_rows;
        if (split)
          sink.write_encoded(y0, rows_of(band), slots[k].bytes);
        else
          sink.rows(y0, rows_of(band), slots[k].rgb.data());
        prog.update(double(y0 + rows_of(band)));
      });
  prog.finish();
}

}  // namespace catoptric
