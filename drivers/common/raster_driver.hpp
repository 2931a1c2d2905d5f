// What the raster drivers (png, pnm, pwg) share: the row-stream entry, banded rendering of the
// subdivision view, and quantisation. Values are linear and clamped, with no gamma curve (the
// scene spec); grey is the Rec. 709 luminance of the linear values.
//
// Each raster driver is one encoder, a RowWriter: rows of linear RGB arrive top to bottom,
// each once, and are written at once. The forest path (draw_raster) feeds it from the banded
// rasteriser; `catoptric render` feeds it from a method that produces rows (open_rows).
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "common/page_geometry.hpp"
#include "driver.hpp"
#include "raster/pixel_render.hpp"

namespace catoptric::drivers {

class RowWriter : public RowSink {
 public:
  // Writes the trailer. The caller commits the OutputFile afterwards.
  virtual void finish() = 0;
};

// A writer whose encoding (quantisation, byte order) is split from its writing, so that the
// banded rasteriser encodes on its worker threads (RowSink::splits): it defines encode() and
// write_encoded(), and rows() is the one followed by the other.
class SplitRowWriter : public RowWriter {
 public:
  void rows(int first_row, int count, const double* rgb) final {
    encode(first_row, count, rgb, bytes_);
    write_encoded(first_row, count, bytes_);
  }
  bool splits() const final { return true; }

 private:
  std::vector<unsigned char> bytes_;
};

// A raster driver's row-stream entry, in its registry row (DriverInfo::raster).
struct RasterFormat {
  double default_dpi;
  // Checks the options (InputError) and writes the file header for a page of
  // page.width_px x page.height_px at page.dpi.
  std::unique_ptr<RowWriter> (*open)(const PageGeometry& page, const DriverOptions& options,
                                     OutputFile& out);
};

// The forest path of every raster driver: resolves the page, renders it band by band and
// streams the rows through the format's writer.
void draw_raster(const RasterFormat& format, ForestSource& source, const DriverOptions& options,
                 OutputFile& out);

// For rows made elsewhere: a width x height raster at options.dpi (or the format's default).
std::unique_ptr<RowWriter> open_rows(const RasterFormat& format, int width, int height,
                                     const DriverOptions& options, OutputFile& out);

// The one quantiser of every raster output: clamp to [0, 1], round, no gamma. NaN gives 0.
// Scaled first and clamped to [0.5, maxval + 0.5) after, the same integers as clamping v to
// [0, 1] first, in a form without branches that GCC vectorises (quantise_row's loops).
inline unsigned quantise_channel(double v, unsigned maxval) {
  double w = v * maxval + 0.5;
  w = w > 0.5 ? w : 0.5;
  w = w < maxval + 0.5 ? w : double(maxval);
  return unsigned(int(w));
}

// Quantises `count` linear values into bytes: one each at 8 bits, two (big-endian, as PNG, PPM
// and PWG store them) at 16. `out` is resized to fit.
void quantise_row(const double* values, size_t count, int bit_depth,
                  std::vector<unsigned char>& out);
// The same without the AVX2 path quantise_row takes where the processor has it (the bytes are
// the same; tests compare the two).
void quantise_row_portable(const double* values, size_t count, int bit_depth,
                           std::vector<unsigned char>& out);

inline double luminance(const double* rgb) {
  return 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
}

// Renders the page band by band into `rows` (linear RGB rows in order; a writer that splits
// its encoding has it done on the rasterising threads).
void render_page(ForestSource& source, const DriverOptions& options, const PageGeometry& page,
                 RowSink& rows);

// Checks --bit-depth against what a driver supports ("8 16" or "1 8 16").
void check_bit_depth(const DriverOptions& options, const char* driver, bool allow_one = false);

}  // namespace catoptric::drivers
