#include "pnm/driver_pnm.hpp"

#include <string>
#include <vector>

#include "core/error.hpp"

namespace catoptric::drivers {

namespace {

class PnmWriter : public SplitRowWriter {
 public:
  PnmWriter(const PageGeometry& page, const std::string& kind, int depth, OutputFile& out)
      : out_(out), w_(page.width_px), kind_(kind), maxval_(depth == 16 ? 65535 : 255) {
    std::string header = (kind == "pbm"   ? "P4\n"
                          : kind == "pgm" ? "P5\n"
                                          : "P6\n") +
                         std::to_string(w_) + " " + std::to_string(page.height_px) + "\n";
    if (kind != "pbm") header += std::to_string(maxval_) + "\n";
    out.write(header.data(), header.size());
  }

  void encode(int, int count, const double* rgb, std::vector<unsigned char>& bytes) const override {
    const int depth = maxval_ > 255 ? 16 : 8;
    std::vector<unsigned char> line;
    std::vector<double> grey;
    bytes.clear();
    for (int r = 0; r < count; ++r) {
      const double* px = rgb + size_t(r) * w_ * 3;
      if (kind_ == "pbm") {
        line.assign((w_ + 7) / 8, 0);
        for (int i = 0; i < w_; ++i)
          if (luminance(px + 3 * i) < 0.5)
            line[i / 8] |= (unsigned char)(0x80 >> (i % 8));  // 1 = black
      } else if (kind_ == "pgm") {
        grey.resize(size_t(w_));
        for (int i = 0; i < w_; ++i) grey[size_t(i)] = luminance(px + 3 * i);
        quantise_row(grey.data(), grey.size(), depth, line);
      } else {
        quantise_row(px, size_t(w_) * 3, depth, line);
      }
      bytes.insert(bytes.end(), line.begin(), line.end());
    }
  }
  void write_encoded(int, int, const std::vector<unsigned char>& bytes) override {
    out_.write(bytes.data(), bytes.size());
  }
  void finish() override {}

 private:
  OutputFile& out_;
  int w_;
  std::string kind_;
  unsigned maxval_;
};

std::unique_ptr<RowWriter> open_pnm(const PageGeometry& page, const DriverOptions& options,
                                    OutputFile& out) {
  std::string kind = options.pnm_kind;
  if (kind.empty()) kind = file_extension(out.path());
  if (kind.empty() || kind == "pnm") kind = "ppm";
  if (kind != "pbm" && kind != "pgm" && kind != "ppm")
    throw InputError("--pnm-kind: expected pbm, pgm or ppm, got \"" + kind + "\"");
  if (kind != "pbm") check_bit_depth(options, "pnm");  // a bitmap is 1 bit whatever is asked
  return std::make_unique<PnmWriter>(page, kind, options.bit_depth, out);
}

}  // namespace

const RasterFormat kPnmFormat = {96, open_pnm};

void draw_pnm(ForestSource& source, const DriverOptions& options, OutputFile& out) {
  draw_raster(kPnmFormat, source, options, out);
}

}  // namespace catoptric::drivers
