#include "raster/band_render.hpp"

#include <algorithm>
#include <memory>
#include <vector>

#include "core/parallel_for.hpp"
#include "core/progress.hpp"

namespace catoptric::raster {

int band_rows(int width) {
  const long budget = 1L << 20, per_px = 64;  // accumulator, colour, coverage, output
  return int(std::clamp(budget / (per_px * std::max(width, 1)), 1L, 64L));
}

int raster_threads(int requested) {
  return std::clamp(resolve_threads(requested), 1, 64);
}

void render_bands(forest::ForestSource& source, const RasterJob& job, RowSink& sink) {
  const int rows = band_rows(job.width), threads = raster_threads(job.threads);
  const int bands = (job.height + rows - 1) / rows;
  const bool split = sink.splits();
  struct Slot {
    std::unique_ptr<BandRaster> raster;
    std::vector<forest::Patch> patches;
    std::vector<double> rgb;
    std::vector<unsigned char> bytes;
  };
  // Two bands per thread under way: while one is rasterised the one before it can be written.
  const size_t in_flight = size_t(threads == 1 ? 1 : 2 * threads);
  std::vector<Slot> slots(std::min<size_t>(in_flight, size_t(std::max(bands, 1))));
  Progress progress("raster", double(job.height), job.progress);
  // The source is read by one stage, one band at a time, in order.
  auto fetch = [&](size_t band, size_t k) {
    Slot& s = slots[k];
    if (!s.raster) {
      s.raster = std::make_unique<BandRaster>(job.width, rows);
      s.raster->use_exact_field(&source.header());
      s.raster->blend_estimates(!job.flat_estimates);
    }
    double y_lo = 0, y_hi = 0;
    band_y_range(job.map, int(band) * rows, rows, y_lo, y_hi);
    s.patches.clear();
    source.subdivision_band(y_lo, y_hi, s.patches);
  };
  auto rasterise = [&](size_t band, size_t k) {
    Slot& s = slots[k];
    const int row0 = int(band) * rows;
    s.raster->begin(row0, std::min(rows, job.height - row0));
    for (const forest::Patch& p : s.patches) s.raster->add_patch(p, job.map);
    s.raster->take(job.background, s.rgb);
    if (split) sink.encode(row0, s.raster->rows(), s.rgb.data(), s.bytes);
  };
  auto write = [&](size_t band, size_t k) {
    Slot& s = slots[k];
    const int row0 = int(band) * rows;
    if (split)
      sink.write_encoded(row0, s.raster->rows(), s.bytes);
    else
      sink.rows(row0, s.raster->rows(), s.rgb.data());
    progress.update(double(std::min(job.height, (int(band) + 1) * rows)));
  };
  ordered_pipeline(size_t(bands), threads, slots.size(), fetch, rasterise, write);
  progress.finish();
}

void render_bands(forest::ForestSource& source, const RasterJob& job, const RowsOut& out) {
  struct Rows : RowSink {
    const RowsOut& out;
    explicit Rows(const RowsOut& o) : out(o) {}
    void rows(int first, int count, const double* rgb) override { out(first, count, rgb); }
  } sink(out);
  render_bands(source, job, sink);
}

}  // namespace catoptric::raster
