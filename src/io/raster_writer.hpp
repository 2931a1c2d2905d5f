// Streaming encoders for raster files: rows arrive top to bottom and are written at once,
// so memory does not grow with the image height. Values are linear, clamped to [0, 1] and
// quantised by rounding, with no gamma curve (the spec).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "io/output_file.hpp"
#include "raster/pixel_render.hpp"

namespace catoptric {

enum class RasterFormat { kPng, kPpm };

// Picks the format from a file extension ("png", "ppm"); throws InputError otherwise.
RasterFormat raster_format_for(const std::string& path_or_ext);

// Quantises a linear value to an integer in [0, maxval].
inline unsigned quantise(double v, unsigned maxval) {
  if (!(v > 0.0)) return 0;  // also NaN
  if (v >= 1.0) return maxval;
  return unsigned(v * maxval + 0.5);
}

// Quantises `count` linear values into bytes: one each at 8 bits, two (big-endian, as PNG, PPM
// and PWG store them) at 16. `out` is resized to fit.
void quantise_row(const double* values, size_t count, int bit_depth, std::vector<unsigned char>& out);

class RasterWriter : public RowSink {
 public:
  // bit_depth: 8 or 16. The file is committed by finish(); destroying it unfinished removes it.
  static std::unique_ptr<RasterWriter> open(RasterFormat format, const std::string& path,
                                            int width, int height, int bit_depth);
  ~RasterWriter() override = default;
  virtual void finish() = 0;
};

}  // namespace catoptric
