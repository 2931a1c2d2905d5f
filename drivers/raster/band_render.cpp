#include "raster/band_render.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <thread>
#include <vector>

namespace catoptric::drivers {

int band_rows(int width) {
  const long budget = 12L << 20, per_px = 64;  // accumulator, colour, coverage, output
  return int(std::clamp(budget / (per_px * std::max(width, 1)), 1L, 64L));
}

int raster_threads(int requested) {
  if (requested <= 0) requested = int(std::thread::hardware_concurrency());
  return std::clamp(requested, 1, 64);
}

void render_bands(ForestSource& source, const RasterJob& job, const RowsOut& out) {
  const int rows = band_rows(job.width), threads = raster_threads(job.threads);
  const int bands = (job.height + rows - 1) / rows;
  struct Slot {
    std::unique_ptr<BandRaster> raster;
    std::vector<forest::Patch> patches;
    std::vector<double> rgb;
  };
  std::vector<Slot> slots(threads);
  for (Slot& s : slots) s.raster = std::make_unique<BandRaster>(job.width, rows);
  for (int first = 0; first < bands; first += threads) {
    const int group = std::min(threads, bands - first);
    // The source is read on this thread only; rasterising runs in parallel.
    for (int k = 0; k < group; ++k) {
      const int row0 = (first + k) * rows;
      double y_lo = 0, y_hi = 0;
      band_y_range(job.map, row0, rows, y_lo, y_hi);
      slots[k].patches.clear();
      source.subdivision_band(y_lo, y_hi, slots[k].patches);
    }
    auto work = [&](int k) {
      Slot& s = slots[k];
      const int row0 = (first + k) * rows;
      s.raster->begin(row0, std::min(rows, job.height - row0));
      for (const forest::Patch& p : s.patches) s.raster->add_patch(p, job.map);
      s.raster->resolve(job.background, s.rgb);
    };
    std::vector<std::thread> pool;
    for (int k = 1; k < group; ++k) pool.emplace_back(work, k);
    work(0);
    for (std::thread& t : pool) t.join();
    for (int k = 0; k < group; ++k) {
      const int row0 = (first + k) * rows;
      out(row0, slots[k].raster->rows(), slots[k].rgb.data());
    }
    if (job.progress)
      std::fprintf(stderr, "\rraster: %d / %d rows", std::min(job.height, (first + group) * rows), job.height);
  }
  if (job.progress) std::fprintf(stderr, "\n");
}

}  // namespace catoptric::drivers
