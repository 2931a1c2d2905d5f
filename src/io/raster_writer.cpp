#include "io/raster_writer.hpp"

#include <png.h>

#include <csetjmp>
#include <vector>

#include "core/error.hpp"

namespace catoptric {
void quantise_row(const double* rgb, size_t n, int bit_depth, std::vector<unsigned char>& out) {
  const unsigned maxval = bit_depth == 16 ? 65535u : 255u;
  out.resize(bit_depth == 16 ? 2 * n : n);
  for (size_t k = 0; k < n; ++k) {
    const unsigned q = quantise(rgb[k], maxval);
    if (bit_depth == 16) {
      out[2 * k] = (unsigned char)(q >> 8);  // both PNG and PPM store 16-bit big-endian
      out[2 * k + 1] = (unsigned char)(q & 255);
    } else {
      out[k] = (unsigned char)q;
    }
  }
}

namespace {

class PpmWriter : public RasterWriter {
 public:
  PpmWriter(const std::string& path, int w, int h, int depth) : file_(path), w_(w), depth_(depth) {
    const std::string header = "P6\n" + std::to_string(w) + " " + std::to_string(h) + "\n" +
                               (depth == 16 ? "65535" : "255") + "\n";
    file_.write(header.data(), header.size());
  }
  void rows(int, int count, const double* rgb) override {
    for (int r = 0; r < count; ++r) {
      quantise_row(rgb + size_t(r) * w_ * 3, size_t(w_) * 3, depth_, line_);
      file_.write(line_.data(), line_.size());
    }
  }
  void finish() override { file_.commit(); }

 private:
  OutputFile file_;
  int w_, depth_;
  std::vector<unsigned char> line_;
};

class PngWriter : public RasterWriter {
 public:
  PngWriter(const std::string& path, int w, int h, int depth) : file_(path), w_(w), depth_(depth) {
    png_ = png_create_write_struct(PNG_LIBPNG_VER_STRING, this, on_error, on_warning);
    info_ = png_ ? png_create_info_struct(png_) : nullptr;
    if (!info_) throw std::runtime_error("libpng: out of memory");
    if (setjmp(png_jmpbuf(png_))) throw std::runtime_error(path + ": libpng: " + error_);
    png_init_io(png_, file_.stream());
    png_set_IHDR(png_, info_, w, h, depth, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(png_, 6);
    png_write_info(png_, info_);
  }
  ~PngWriter() override { png_destroy_write_struct(&png_, &info_); }
  void rows(int, int count, const double* rgb) override {
    if (setjmp(png_jmpbuf(png_))) throw std::runtime_error(file_.path() + ": libpng: " + error_);
    for (int r = 0; r < count; ++r) {
      quantise_row(rgb + size_t(r) * w_ * 3, size_t(w_) * 3, depth_, line_);
      png_write_row(png_, line_.data());
    }
  }
  void finish() override {
    if (setjmp(png_jmpbuf(png_))) throw std::runtime_error(file_.path() + ": libpng: " + error_);
    png_write_end(png_, nullptr);
    file_.commit();
  }

 private:
  static void on_error(png_structp png, png_const_charp msg) {
    static_cast<PngWriter*>(png_get_error_ptr(png))->error_ = msg;
    png_longjmp(png, 1);
  }
  static void on_warning(png_structp, png_const_charp) {}

  OutputFile file_;
  int w_, depth_;
  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
  std::string error_;
  std::vector<unsigned char> line_;
};

}  // namespace

RasterFormat raster_format_for(const std::string& path_or_ext) {
  std::string ext = file_extension(path_or_ext);
  if (ext.empty()) ext = path_or_ext;
  if (ext == "png") return RasterFormat::kPng;
  if (ext == "ppm") return RasterFormat::kPpm;
  throw InputError(path_or_ext + ": unknown raster output type \"" + ext + "\" (known: png, ppm)");
}

std::unique_ptr<RasterWriter> RasterWriter::open(RasterFormat format, const std::string& path,
                                                 int width, int height, int bit_depth) {
  if (bit_depth != 8 && bit_depth != 16)
    throw InputError("--bit-depth: must be 8 or 16, got " + std::to_string(bit_depth));
  if (format == RasterFormat::kPpm) return std::make_unique<PpmWriter>(path, width, height, bit_depth);
  return std::make_unique<PngWriter>(path, width, height, bit_depth);
}

}  // namespace catoptric
