#include "raster/band_render.hpp"

#include <algorithm>
#include <memory>
#include <vector>

#include "core/parallel_for.hpp"
#include "core/progress.hpp"

namespace catoptric::raster {

int band_rows(int width) {
  const long budget = 8L << 20, per_px = 64;  // accumulator, colour, coverage, output
  return int(std::clamp(budget / (per_px * std::max(width, 1)), 1L, 64L));
}

int raster_threads(int requested) {
  return std::clamp(resolve_threads(requested), 1, 64);
}

void render_bands(forest::ForestSource& source, const RasterJob& job, const RowsOut& out) {
  const int rows = band_rows(job.width), threads = raster_threads(job.threads);
  const int bands = (job.height + rows - 1) / rows;
  struct Slot {
    std::unique_ptr<BandRaster> raster;
    std::vector<forest::Patch> patches;
    std::vector<double> rgb;
  };
  // Two sets of `threads` bands: one is rasterised while the other is written out.
  std::vector<Slot> sets[2];
  for (auto& set : sets) {
    set.resize(threads);
    for (Slot& s : set) {
      s.raster = std::make_unique<BandRaster>(job.width, rows);
      s.raster->use_exact_field(&source.header());
    }
  }
  auto group_size = [&](int first) { return std::min(threads, bands - first); };
  // The source is read on this thread only.
  auto fetch = [&](int first, std::vector<Slot>& set) {
    for (int k = 0; k < group_size(first); ++k) {
      double y_lo = 0, y_hi = 0;
      band_y_range(job.map, (first + k) * rows, rows, y_lo, y_hi);
      set[k].patches.clear();
      source.subdivision_band(y_lo, y_hi, set[k].patches);
    }
  };
  auto rasterise = [&](int first, std::vector<Slot>& set, size_t k) {
    Slot& s = set[k];
    const int row0 = (first + int(k)) * rows;
    s.raster->begin(row0, std::min(rows, job.height - row0));
    for (const forest::Patch& p : s.patches) s.raster->add_patch(p, job.map);
    s.raster->resolve(job.background, s.rgb);
  };
  Progress progress("raster", double(job.height), job.progress);
  auto write = [&](int first, std::vector<Slot>& set) {
    for (int k = 0; k < group_size(first); ++k)
      out((first + k) * rows, set[k].raster->rows(), set[k].rgb.data());
    progress.update(double(std::min(job.height, (first + threads) * rows)));
  };
  if (bands > 0) {
    fetch(0, sets[0]);
    parallel_for(size_t(group_size(0)), threads, [&](size_t k) { rasterise(0, sets[0], k); });
  }
  for (int g = 0, first = 0; first < bands; ++g, first += threads) {
    std::vector<Slot>& done = sets[g % 2];
    const int next = first + threads;
    if (next >= bands) {
      write(first, done);
      break;
    }
    std::vector<Slot>& ahead = sets[(g + 1) % 2];
    fetch(next, ahead);
    // Index 0 writes the finished group (in order) while the others rasterise the next one.
    parallel_for(size_t(group_size(next)) + 1, threads + 1, [&](size_t i) {
      if (i == 0)
        write(first, done);
      else
        rasterise(next, ahead, i - 1);
    });
  }
  progress.finish();
}

}  // namespace catoptric::raster
