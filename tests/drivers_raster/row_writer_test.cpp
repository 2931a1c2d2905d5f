// The raster drivers' row-stream entry (drivers/common/raster_driver.hpp), as `render` uses
// it: PNG and PPM files decoded by third-party readers (netpbm) must hold the quantised linear
// values: clamped to [0, 1], rounded, no gamma curve.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.hpp"
#include "io/output_file.hpp"
#include "png/driver_png.hpp"
#include "pnm/driver_pnm.hpp"
#include "pwg/driver_pwg.hpp"
#include "test_support.hpp"

namespace catoptric::drivers {
namespace {

// A 3 x 2 image covering clamping, rounding and both extremes.
Image test_image() {
  Image img(3, 2);
  const double v[] = {-0.5,  0.0,   1.0,  0.5,  0.25,      2.0,       0.1, 0.2, 0.3,
                      0.999, 0.001, 0.75, 1e-9, 0.5 / 255, 1.5 / 255, 0.9, 0.8, 0.7};
  std::copy(std::begin(v), std::end(v), img.rgb.begin());
  return img;
}

// quantise_row (through quantise_channel, branch-free so that it vectorises) against the rule
// written out: NaN and values <= 0 give 0, values >= 1 the largest code, others round half up;
// at 8 and 16 bits; and its portable path (no AVX2) byte for byte.
TEST(QuantiseRow, ClampsAndRoundsLikeTheRule) {
  std::vector<double> v = {std::nan(""), -INFINITY, -1.0, -0.0, 0.0, 1e-300, 0.5 / 255, 0.5 / 65535, 0.25,
                           0.5, 1 - 1e-16, 1.0, 1.0 + 1e-12, 7.0, INFINITY};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.1, 1.1);
  for (int i = 0; i < 5000; ++i) v.push_back(u(rng));
  for (int k = 0; k <= 255; ++k) v.push_back((k + 0.5) / 255), v.push_back(std::nextafter((k + 0.5) / 255, 0.0));
  for (int depth : {8, 16}) {
    const double top = depth == 16 ? 65535 : 255;
    std::vector<unsigned char> out, portable;
    quantise_row(v.data(), v.size(), depth, out);
    ASSERT_EQ(out.size(), v.size() * (depth == 16 ? 2 : 1));
    // The path without AVX2 (what processors without it run) gives the same bytes.
    quantise_row_portable(v.data(), v.size(), depth, portable);
    EXPECT_TRUE(portable == out) << depth << " bits";
    for (size_t i = 0; i < v.size(); ++i) {
      const double c = std::isnan(v[i]) ? 0.0 : std::min(std::max(v[i], 0.0), 1.0);
      const unsigned want = unsigned(std::floor(c * top + 0.5));
      const unsigned got = depth == 16 ? unsigned(out[2 * i]) << 8 | out[2 * i + 1] : out[i];
      EXPECT_EQ(got, want) << "value " << v[i] << " at " << depth << " bits";
    }
  }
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

void check(const RasterFormat& fmt, const char* ext, int depth) {
  const std::string dir = test::temp_dir(), path = dir + "/img." + ext;
  const Image img = test_image();
  DriverOptions opt;
  opt.bit_depth = depth;
  OutputFile out(path);
  auto w = open_rows(fmt, 3, 2, opt, out);
  w->rows(0, 2, img.rgb.data());
  w->finish();
  out.commit();
  const std::string cmd = &fmt == &kPngFormat ? "pngtopnm -plain " + path : "pnmtoplainpnm " + path;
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

TEST(RowWriter, Png8) {
  check(kPngFormat, "png", 8);
}
TEST(RowWriter, Png16) {
  check(kPngFormat, "png", 16);
}
TEST(RowWriter, Ppm8) {
  check(kPnmFormat, "ppm", 8);
}
TEST(RowWriter, Ppm16) {
  check(kPnmFormat, "ppm", 16);
}

// An error before the end (here: the writer and its file dropped half-way) leaves no file,
// for every raster driver.
TEST(RowWriter, UnfinishedWriterLeavesNothing) {
  for (const auto& [fmt, ext] :
       {std::pair{&kPngFormat, "png"}, {&kPnmFormat, "ppm"}, {&kPwgFormat, "pwg"}}) {
    const std::string dir = test::temp_dir();
    {
      OutputFile out(dir + "/gone." + ext);
      auto w = open_rows(*fmt, 3, 2, DriverOptions{}, out);
      const Image img = test_image();
      w->rows(0, 1, img.rgb.data());
    }
    EXPECT_EQ(test::run_shell("ls -A " + dir).out, "") << ext;
  }
}

TEST(RowWriter, BadBitDepthIsAnInputError) {
  for (const RasterFormat* fmt : {&kPngFormat, &kPnmFormat, &kPwgFormat}) {
    const std::string dir = test::temp_dir();
    DriverOptions opt;
    opt.bit_depth = 12;
    OutputFile out(dir + "/x.png");
    EXPECT_THROW(open_rows(*fmt, 3, 2, opt, out), InputError);
  }
}

}  // namespace
}  // namespace catoptric::drivers
