#include "raster/pixel_render.hpp"

#include <algorithm>
#include <cstring>

#include "core/parallel_for.hpp"
#include "core/progress.hpp"

namespace catoptric {

void Image::rows(int first_row, int count, const double* src) {
  std::memcpy(&rgb[size_t(first_row) * width * 3], src, sizeof(double) * size_t(count) * width * 3);
}

void sample_image(const PixelGrid& grid, const SampleOptions& opt, const ColourAt& colour,
                  RowSink& sink) {
  const int W = grid.width, H = grid.height, N = std::max(1, opt.spp);
  // Bands keep memory bounded for huge rasters while giving every thread plenty of rows.
  const int band = std::max(1, std::min(H, int((size_t(1) << 22) / (size_t(W) * 3 + 1)) + 1));
  std::vector<double> buf(size_t(band) * W * 3);
  Progress progress(opt.label, double(H), opt.progress);
  const double inv = 1.0 / (double(N) * N);
  for (int y0 = 0; y0 < H; y0 += band) {
    const int rows = std::min(band, H - y0);
    parallel_for(size_t(rows), opt.threads, [&](size_t r) {
      const int j = y0 + int(r);
      double* out = &buf[size_t(r) * W * 3];
      for (int i = 0; i < W; ++i) {
        Rgb sum(0.0);
        for (int b = 0; b < N; ++b) {
          // Sub-pixel centre in continuous pixel units; x_at adds the half pixel itself.
          const double y = grid.y_at(j + (b + 0.5) / N - 0.5);
          for (int a = 0; a < N; ++a) sum += colour(grid.x_at(i + (a + 0.5) / N - 0.5), y);
        }
        if (N > 1) sum *= inv;
        out[3 * i] = sum.x;
        out[3 * i + 1] = sum.y;
        out[3 * i + 2] = sum.z;
      }
    });
    sink.rows(y0, rows, buf.data());
    progress.update(double(y0 + rows));
  }
  progress.finish();
}

}  // namespace catoptric
