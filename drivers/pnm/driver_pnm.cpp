#include "pnm/driver_pnm.hpp"

#include <vector>

#include "common/raster_driver.hpp"
#include "core/error.hpp"

namespace catoptric::drivers {

void draw_pnm(ForestSource& source, const DriverOptions& options, OutputFile& out) {
  std::string kind = options.pnm_kind;
  if (kind.empty()) kind = file_extension(out.path());
  if (kind.empty() || kind == "pnm") kind = "ppm";
  if (kind != "pbm" && kind != "pgm" && kind != "ppm")
    throw InputError("--pnm-kind: expected pbm, pgm or ppm, got \"" + kind + "\"");
  DriverOptions opt = options;
  if (kind == "pbm")
    opt.bit_depth = 1;
  else
    check_bit_depth(opt, "pnm");
  const PageGeometry page = resolve_page(source.header(), opt, 96);
  const int w = page.width_px;
  const unsigned maxval = opt.bit_depth == 16 ? 65535 : 255;
  std::string header = (kind == "pbm"   ? "P4\n"
                        : kind == "pgm" ? "P5\n"
                                        : "P6\n") +
                       std::to_string(w) + " " + std::to_string(page.height_px) + "\n";
  if (kind != "pbm") header += std::to_string(maxval) + "\n";
  out.write(header.data(), header.size());
  std::vector<unsigned char> line;
  render_page(source, opt, page, [&](int, int count, const double* rgb) {
    for (int r = 0; r < count; ++r) {
      const double* px = rgb + size_t(r) * w * 3;
      line.clear();
      if (kind == "pbm") {
        line.assign((w + 7) / 8, 0);
        for (int i = 0; i < w; ++i)
          if (luminance(px + 3 * i) < 0.5)
            line[i / 8] |= (unsigned char)(0x80 >> (i % 8));  // 1 = black
      } else {
        const int channels = kind == "pgm" ? 1 : 3;
        for (int i = 0; i < w; ++i)
          for (int c = 0; c < channels; ++c) {
            const unsigned q =
                quantise_channel(channels == 1 ? luminance(px + 3 * i) : px[3 * i + c], maxval);
            if (maxval > 255) line.push_back((unsigned char)(q >> 8));
            line.push_back((unsigned char)(q & 255));
          }
      }
      out.write(line.data(), line.size());
    }
  });
}

}  // namespace catoptric::drivers
