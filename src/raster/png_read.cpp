#include "raster/png_read.hpp"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>

#include "core/error.hpp"

namespace catoptric {
namespace {

struct ReadState {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~ReadState() { png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); }
};

void on_error(png_structp png, png_const_charp msg) {
  std::snprintf(static_cast<char*>(png_get_error_ptr(png)), 200, "%s", msg);
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}

}  // namespace

Image read_png(const std::string& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> fp(std::fopen(path.c_str(), "rb"), std::fclose);
  if (!fp) throw InputError(path + ": cannot open: " + std::strerror(errno));
  char message[200] = "not a PNG";
  ReadState st;
  st.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, message, on_error, on_warning);
  if (!st.png) throw std::bad_alloc();
  st.info = png_create_info_struct(st.png);
  if (!st.info) throw std::bad_alloc();
  Image out;
  if (setjmp(png_jmpbuf(st.png))) throw InputError(path + ": " + message);
  png_init_io(st.png, fp.get());
  // The stored values as they are: palette and low bit depths expanded, grey to RGB, alpha
  // dropped, and no gamma transformation whatever the gAMA/sRGB chunks say.
  png_read_png(st.png, st.info,
               PNG_TRANSFORM_EXPAND | PNG_TRANSFORM_STRIP_ALPHA | PNG_TRANSFORM_GRAY_TO_RGB,
               nullptr);
  const int w = int(png_get_image_width(st.png, st.info));
  const int h = int(png_get_image_height(st.png, st.info));
  const int depth = png_get_bit_depth(st.png, st.info);
  const int channels = png_get_channels(st.png, st.info);
  if (channels != 3 || (depth != 8 && depth != 16))
    throw InputError(path + ": unexpected PNG layout after expansion");
  png_bytepp rows = png_get_rows(st.png, st.info);
  out = Image(w, h);
  const double maxval = depth == 16 ? 65535.0 : 255.0;
  for (int j = 0; j < h; ++j) {
    const png_bytep r = rows[j];
    double* dst = out.at(0, j);
    for (int k = 0; k < 3 * w; ++k)
      dst[k] = (depth == 16 ? (unsigned(r[2 * k]) << 8 | r[2 * k + 1]) : r[k]) / maxval;
  }
  return out;
}

}  // namespace catoptric
