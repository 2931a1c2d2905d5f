#include "png/driver_png.hpp"

#include <png.h>

#include <algorithm>
#include <csetjmp>
#include <stdexcept>
#include <vector>

namespace catoptric::drivers {

namespace {

class PngWriter : public SplitRowWriter {
 public:
  PngWriter(const PageGeometry& page, int depth, OutputFile& out)
      : out_(out), w_(page.width_px), depth_(depth) {
    png_ = png_create_write_struct(PNG_LIBPNG_VER_STRING, this, on_error, on_warning);
    info_ = png_ ? png_create_info_struct(png_) : nullptr;
    if (!info_) throw std::runtime_error("libpng: out of memory");
    // libpng reports errors by longjmp; each call that may fail is wrapped in its own setjmp.
    if (setjmp(png_jmpbuf(png_))) fail();
    png_init_io(png_, out.stream());
    png_set_IHDR(png_, info_, w_, page.height_px, depth, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    const png_uint_32 ppm = png_uint_32(page.dpi / 0.0254 + 0.5);
    png_set_pHYs(png_, info_, ppm, ppm, PNG_RESOLUTION_METER);
    png_set_compression_level(png_, 6);
    png_set_filter(png_, 0, PNG_FILTER_UP);  // cheap, and the pictures are smooth between edges
    png_write_info(png_, info_);
  }
  ~PngWriter() override { png_destroy_write_struct(&png_, &info_); }

  void encode(int, int count, const double* rgb, std::vector<unsigned char>& bytes) const override {
    quantise_row(rgb, size_t(count) * w_ * 3, depth_, bytes);
  }
  void write_encoded(int, int count, const std::vector<unsigned char>& bytes) override {
    if (setjmp(png_jmpbuf(png_))) fail();
    const size_t row_bytes = bytes.size() / size_t(std::max(count, 1));
    for (int r = 0; r < count; ++r)
      png_write_row(png_, const_cast<unsigned char*>(bytes.data() + size_t(r) * row_bytes));
  }
  void finish() override {
    if (setjmp(png_jmpbuf(png_))) fail();
    png_write_end(png_, nullptr);
  }

 private:
  [[noreturn]] void fail() { throw std::runtime_error(out_.path() + ": libpng: " + error_); }
  static void on_error(png_structp png, png_const_charp msg) {
    static_cast<PngWriter*>(png_get_error_ptr(png))->error_ = msg;
    png_longjmp(png, 1);
  }
  static void on_warning(png_structp, png_const_charp) {}

  OutputFile& out_;
  int w_, depth_;
  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
  std::string error_;
};

std::unique_ptr<RowWriter> open_png(const PageGeometry& page, const DriverOptions& options,
                                    OutputFile& out) {
  check_bit_depth(options, "png");
  return std::make_unique<PngWriter>(page, options.bit_depth, out);
}

}  // namespace

const RasterFormat kPngFormat = {96, open_png};

void draw_png(ForestSource& source, const DriverOptions& options, OutputFile& out) {
  draw_raster(kPngFormat, source, options, out);
}

}  // namespace catoptric::drivers
