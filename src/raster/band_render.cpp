#include "raster/band_render.hpp"
#include "core/progress.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <thread>
#include <vector>

namespace catoptric::raster {

int band_rows(int width) {
  const long budget = 8L << 20, per_px = 64;  // accumulator, colour, coverage, output
  return int(std::clamp(budget / (per_px * std::max(width, 1)), 1L, 64L));
}

int raster_threads(int requested) {
  if (requested <= 0) requested = int(std::thread::hardware_concurrency());
  return std::clamp(requested, 1, 64);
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
    for (Slot& s : set) s.raster = std::make_unique<BandRaster>(job.width, rows);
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
  auto start = [&](int first, std::vector<Slot>& set) {
    std::vector<std::thread> pool;
    for (int k = 0; k < group_size(first); ++k)
      pool.emplace_back([&, first, k]() {
        Slot& s = set[k];
        const int row0 = (first + k) * rows;
        s.raster->begin(row0, std::min(rows, job.height - row0));
        for (const forest::Patch& p : s.patches) s.raster->add_patch(p, job.map);
        s.raster->resolve(job.background, s.rgb);
      });
    return pool;
  };
  auto join = [](std::vector<std::thread>& pool) {
    for (std::thread& t : pool) t.join();
    pool.clear();
  };
  Progress progress("raster", double(job.height), job.progress);
  std::vector<std::thread> running;
  struct Joiner {  // never leave threads running on an exception from the sink
    std::vector<std::thread>& pool;
    ~Joiner() {
      for (std::thread& t : pool)
        if (t.joinable()) t.join();
    }
  } joiner{running};
  if (bands > 0) {
    fetch(0, sets[0]);
    running = start(0, sets[0]);
  }
  for (int g = 0, first = 0; first < bands; ++g, first += threads) {
    join(running);
    std::vector<Slot>& done = sets[g % 2];
    if (first + threads < bands) {
      fetch(first + threads, sets[(g + 1) % 2]);
      running = start(first + threads, sets[(g + 1) % 2]);
    }
    for (int k = 0; k < group_size(first); ++k)
      out((first + k) * rows, done[k].raster->rows(), done[k].rgb.data());
    progress.update(double(std::min(job.height, (first + threads) * rows)));
  }
  progress.finish();
}

}  // namespace catoptric::raster
