#include "common/raster_driver.hpp"

#include "core/error.hpp"
#include "raster/band_render.hpp"

namespace catoptric::drivers {

namespace {

// The loops quantise_row runs, compiled twice below.
[[gnu::always_inline]] inline void quantise_values(const double* values, size_t n, int bit_depth,
                                                   unsigned char* o) {
  if (bit_depth == 16) {
    for (size_t k = 0; k < n; ++k) {
      const unsigned q = quantise_channel(values[k], 65535u);
      o[2 * k] = (unsigned char)(q >> 8);
      o[2 * k + 1] = (unsigned char)(q & 255);
    }
  } else {
    for (size_t k = 0; k < n; ++k) o[k] = (unsigned char)quantise_channel(values[k], 255u);
  }
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define CATOPTRIC_QUANTISE_AVX2 1
// Four doubles a step and cheaper packing; the same arithmetic (no FMA), so the same bytes.
[[gnu::target("avx2")]] void quantise_values_avx2(const double* values, size_t n, int bit_depth,
                                                  unsigned char* o) {
  quantise_values(values, n, bit_depth, o);
}
#endif

}  // namespace

void quantise_row_portable(const double* values, size_t n, int bit_depth,
                           std::vector<unsigned char>& out) {
  out.resize(bit_depth == 16 ? 2 * n : n);
  quantise_values(values, n, bit_depth, out.data());
}

void quantise_row(const double* values, size_t n, int bit_depth, std::vector<unsigned char>& out) {
  out.resize(bit_depth == 16 ? 2 * n : n);
#ifdef CATOPTRIC_QUANTISE_AVX2
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2) return quantise_values_avx2(values, n, bit_depth, out.data());
#endif
  quantise_values(values, n, bit_depth, out.data());
}

void render_page(ForestSource& source, const DriverOptions& options, const PageGeometry& page,
                 RowSink& rows) {
  raster::RasterJob job;
  job.width = page.width_px, job.height = page.height_px;
  job.map = page.map;
  job.background = source.header().background;
  job.threads = options.threads;
  job.progress = options.progress;
  job.flat_estimates = options.flat_estimates;
  raster::render_bands(source, job, rows);
}

void draw_raster(const RasterFormat& format, ForestSource& source, const DriverOptions& options,
                 OutputFile& out) {
  const PageGeometry page = resolve_page(source.header(), options, format.default_dpi);
  const std::unique_ptr<RowWriter> writer = format.open(page, options, out);
  render_page(source, options, page, *writer);
  writer->finish();
}

std::unique_ptr<RowWriter> open_rows(const RasterFormat& format, int width, int height,
                                     const DriverOptions& options, OutputFile& out) {
  PageGeometry page;
  page.width_px = width, page.height_px = height;
  page.dpi = resolve_dpi(options, format.default_dpi);
  return format.open(page, options, out);
}

void check_bit_depth(const DriverOptions& options, const char* driver, bool allow_one) {
  if (options.bit_depth == 8 || options.bit_depth == 16 || (allow_one && options.bit_depth == 1))
    return;
  throw InputError(std::string("--bit-depth: the ") + driver + " driver writes " +
                   (allow_one ? "1 (pbm), 8 or 16" : "8 or 16") + " bits, got " +
                   std::to_string(options.bit_depth));
}

}  // namespace catoptric::drivers
