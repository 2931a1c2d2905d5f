// PNG and PPM files decoded by third-party readers (netpbm) must hold the quantised linear
// values: clamped to [0, 1], rounded, no gamma curve.
#include <gtest/gtest.h>

#include "io/raster_writer.hpp"
#include "test_support.hpp"

namespace catoptric {
namespace {

// A 3 x 2 image covering clamping, rounding and both extremes.
Image test_image() {
  Image img(3, 2);
  const double v[] = {-0.5, 0.0, 1.0,  0.5, 0.25, 2.0,  0.1, 0.2, 0.3,
                      0.999, 0.001, 0.75,  1e-9, 0.5 / 255, 1.5 / 255,  0.9, 0.8, 0.7};
  std::copy(std::begin(v), std::end(v), img.rgb.begin());
  return img;
}

// Reads a plain (ASCII) PPM produced by netpbm's pnmtoplainpnm / pngtopnm -plain.
std::vector<unsigned> plain_values(const std::string& text, unsigned& maxval) {
  std::istringstream in(text);
  std::string magic;
  unsigned w, h;
  in >> magic >> w >> h >> maxval;
  std::vector<unsigned> out;
  for (unsigned v; in >> v;) out.push_back(v);
  return out;
}

void check(RasterFormat fmt, const char* ext, int depth) {
  const std::string dir = test::temp_dir(), path = dir + "/img." + ext;
  const Image img = test_image();
  auto w = RasterWriter::open(fmt, path, 3, 2, depth);
  w->rows(0, 2, img.rgb.data());
  w->finish();
  const std::string cmd = fmt == RasterFormat::kPng ? "pngtopnm -plain " + path : "pnmtoplainpnm " + path;
  const auto r = test::run_shell(cmd);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  unsigned maxval = 0;
  const auto vals = plain_values(r.out, maxval);
  ASSERT_EQ(maxval, depth == 16 ? 65535u : 255u);
  ASSERT_EQ(vals.size(), 18u);
  for (size_t k = 0; k < 18; ++k) {
    const double v = std::min(1.0, std::max(0.0, img.rgb[k]));
    EXPECT_EQ(vals[k], unsigned(std::lround(v * maxval))) << ext << depth << " value " << k;
  }
}

TEST(RasterWriter, Png8) { check(RasterFormat::kPng, "png", 8); }
TEST(RasterWriter, Png16) { check(RasterFormat::kPng, "png", 16); }
TEST(RasterWriter, Ppm8) { check(RasterFormat::kPpm, "ppm", 8); }
TEST(RasterWriter, Ppm16) { check(RasterFormat::kPpm, "ppm", 16); }

TEST(RasterWriter, UnfinishedWriterLeavesNothing) {
  const std::string dir = test::temp_dir();
  {
    auto w = RasterWriter::open(RasterFormat::kPng, dir + "/gone.png", 3, 2, 8);
    const Image img = test_image();
    w->rows(0, 1, img.rgb.data());
  }  // destroyed before finish(): an error path
  EXPECT_EQ(test::run_shell("ls -A " + dir).out, "");
}

TEST(RasterWriter, FormatFromExtension) {
  EXPECT_EQ(raster_format_for("x/y.PNG"), RasterFormat::kPng);
  EXPECT_EQ(raster_format_for("a.ppm"), RasterFormat::kPpm);
  EXPECT_THROW(raster_format_for("a.tif"), std::exception);
  EXPECT_THROW(raster_format_for("noext"), std::exception);
}

}  // namespace
}  // namespace catoptric
