#include "png/driver_png.hpp"

#include <png.h>

#include <csetjmp>
#include <stdexcept>
#include <vector>

#include "common/raster_driver.hpp"

namespace catoptric::drivers {

namespace {

struct PngState {
  png_structp png = nullptr;
  png_infop info = nullptr;
  std::string error;
  ~PngState() { png_destroy_write_struct(&png, &info); }
};

void on_error(png_structp png, png_const_charp msg) {
  static_cast<PngState*>(png_get_error_ptr(png))->error = msg;
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}

}  // namespace

void draw_png(ForestSource& source, const DriverOptions& options, OutputFile& out) {
  check_bit_depth(options, "png");
  const PageGeometry page = resolve_page(source.header(), options, 96);
  const int w = page.width_px, depth = options.bit_depth;
  PngState s;
  s.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &s, on_error, on_warning);
  s.info = s.png ? png_create_info_struct(s.png) : nullptr;
  if (!s.info) throw std::runtime_error("libpng: out of memory");
  // libpng reports errors by longjmp; each call that may fail is wrapped in its own setjmp.
  if (setjmp(png_jmpbuf(s.png))) throw std::runtime_error(out.path() + ": libpng: " + s.error);
  png_init_io(s.png, out.stream());
  png_set_IHDR(s.png, s.info, w, page.height_px, depth, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  const png_uint_32 ppm = png_uint_32(page.dpi / 0.0254 + 0.5);
  png_set_pHYs(s.png, s.info, ppm, ppm, PNG_RESOLUTION_METER);
  png_set_compression_level(s.png, 6);
  png_set_filter(s.png, 0, PNG_FILTER_UP);  // cheap, and the pictures are smooth between edges
  png_write_info(s.png, s.info);
  std::vector<unsigned char> line(size_t(w) * 3 * (depth / 8));
  render_page(source, options, page, [&](int, int count, const double* rgb) {
    if (setjmp(png_jmpbuf(s.png))) throw std::runtime_error(out.path() + ": libpng: " + s.error);
    for (int r = 0; r < count; ++r) {
      quantise_row(rgb + size_t(r) * w * 3, size_t(w) * 3, depth, line);
      png_write_row(s.png, line.data());
    }
  });
  if (setjmp(png_jmpbuf(s.png))) throw std::runtime_error(out.path() + ": libpng: " + s.error);
  png_write_end(s.png, nullptr);
}

}  // namespace catoptric::drivers
