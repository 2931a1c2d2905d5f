#include "pwg/driver_pwg.hpp"

#include <cmath>
#include <cstring>
#include <vector>

#include "common/raster_driver.hpp"

namespace catoptric::drivers {

namespace {

constexpr size_t kHeaderBytes = 1796;

// Field offsets in the page header (cups_page_header2_t as PWG 5102.4 lays it out).
enum : size_t {
  kMediaClass = 0,
  kHWResolution = 276,
  kPageSize = 352,
  kWidth = 372,
  kHeight = 376,
  kBitsPerColor = 384,
  kBitsPerPixel = 388,
  kBytesPerLine = 392,
  kColorOrder = 396,
  kColorSpace = 400,
  kNumColors = 420,
  kInteger = 452,
  kPageSizeName = 1732,
};

void put_be32(std::string& h, size_t at, uint32_t v) {
  for (int k = 0; k < 4; ++k) h[at + k] = char((v >> (24 - 8 * k)) & 255);
}

std::string pwg_media_name(const std::string& page) {
  std::string p;
  for (char c : page) p += char(std::tolower(static_cast<unsigned char>(c)));
  if (p == "a4") return "iso_a4_210x297mm";
  if (p == "a3") return "iso_a3_297x420mm";
  if (p == "a5") return "iso_a5_148x210mm";
  if (p == "letter") return "na_letter_8.5x11in";
  if (p == "legal") return "na_legal_8.5x14in";
  return "";
}

}  // namespace

void pwg_encode_line(const unsigned char* line, int pixels, int bpp, std::string& out) {
  auto same = [&](int a, int b) {
    return std::memcmp(line + size_t(a) * bpp, line + size_t(b) * bpp, bpp) == 0;
  };
  int i = 0;
  while (i < pixels) {
    int run = 1;
    while (i + run < pixels && run < 128 && same(i, i + run)) ++run;
    if (run >= 2 || i + 1 == pixels) {  // 0..127: the next pixel repeated byte + 1 times
      out.push_back(char(run - 1));
      out.append(reinterpret_cast<const char*>(line + size_t(i) * bpp), bpp);
      i += run;
      continue;
    }
    // Literal pixels up to the next run of two (129..255: 257 - byte pixels follow).
    int lit = 1;
    while (i + lit < pixels && lit < 128 && !(i + lit + 1 < pixels && same(i + lit, i + lit + 1)))
      ++lit;
    if (lit == 1) {
      out.push_back(char(0));
    } else {
      out.push_back(char(257 - lit));
    }
    out.append(reinterpret_cast<const char*>(line + size_t(i) * bpp), size_t(lit) * bpp);
    i += lit;
  }
}

void draw_pwg(ForestSource& source, const DriverOptions& options, OutputFile& out) {
  check_bit_depth(options, "pwg");
  const PageGeometry page = resolve_page(source.header(), options, 300);
  const int w = page.width_px, h = page.height_px, depth = options.bit_depth;
  const int bpp = 3 * depth / 8;
  const uint32_t dpi = uint32_t(std::lround(page.dpi));

  std::string head(kHeaderBytes, '\0');
  std::memcpy(&head[kMediaClass], "PwgRaster", 9);
  put_be32(head, kHWResolution, dpi), put_be32(head, kHWResolution + 4, dpi);
  put_be32(head, kPageSize, uint32_t(std::lround(w * 72.0 / page.dpi)));
  put_be32(head, kPageSize + 4, uint32_t(std::lround(h * 72.0 / page.dpi)));
  put_be32(head, kWidth, uint32_t(w)), put_be32(head, kHeight, uint32_t(h));
  put_be32(head, kBitsPerColor, uint32_t(depth)),
      put_be32(head, kBitsPerPixel, uint32_t(3 * depth));
  put_be32(head, kBytesPerLine, uint32_t(w * bpp));
  put_be32(head, kColorOrder, 0);   // chunky
  put_be32(head, kColorSpace, 19);  // sRGB
  put_be32(head, kNumColors, 3);
  put_be32(head, kInteger + 0, 1);             // TotalPageCount
  put_be32(head, kInteger + 4, 1);             // CrossFeedTransform
  put_be32(head, kInteger + 8, 1);             // FeedTransform
  put_be32(head, kInteger + 20, uint32_t(w));  // ImageBoxRight
  put_be32(head, kInteger + 24, uint32_t(h));  // ImageBoxBottom
  const std::string media = pwg_media_name(options.page);
  std::memcpy(&head[kPageSizeName], media.data(), media.size());
  out.write("RaS2", 4);
  out.write(head.data(), head.size());

  // Identical consecutive lines share one encoding: a repeat byte (count - 1, up to 256).
  std::vector<unsigned char> line(size_t(w) * bpp), pending(line.size());
  int repeat = 0;  // lines held in `pending`
  std::string enc;
  auto flush = [&]() {
    if (repeat == 0) return;
    enc.clear();
    enc.push_back(char(repeat - 1));
    pwg_encode_line(pending.data(), w, bpp, enc);
    out.write(enc.data(), enc.size());
    repeat = 0;
  };
  render_page(source, options, page, [&](int, int count, const double* rgb) {
    for (int r = 0; r < count; ++r) {
      quantise_row(rgb + size_t(r) * w * 3, size_t(w) * 3, depth, line);
      if (repeat > 0 && repeat < 256 && line == pending) {
        ++repeat;
        continue;
      }
      flush();
      pending.swap(line);
      repeat = 1;
    }
  });
  flush();
}

}  // namespace catoptric::drivers
