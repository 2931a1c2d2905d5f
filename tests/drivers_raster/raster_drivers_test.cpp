// The raster drivers through the CLI, decoded by third-party tools (netpbm, pngcheck, libcups,
// rastertopdf + pdftoppm) and compared with a reference computed here without the rasteriser
// the drivers call: a forest of straight-edged patches whose picture is the exact area of each
// polygon in each pixel (polygon_forest.hpp).
#include <cups/raster.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <sstream>

#include "fixtures/forest_fixtures.hpp"
#include "forest/file/forest_file.hpp"
#include "polygon_forest.hpp"
#include "test_support.hpp"

namespace catoptric::drivers {
namespace {

using test::run_cli;
using test::run_shell;

using test::parse_pnm;
using Pnm = test::Picture;

// The reference at w x h on the default page (the image plane fitted and centred), exact.
std::vector<double> reference(int w, int h) {
  const forest::Forest f = test::polygon_forest();
  const double scale = std::min(w / (2 * f.camera.half_width), h / (2 * f.camera.half_height));
  return test::exact_polygon_picture(w, h, scale, w / 2.0, h / 2.0);
}

// Rounding to the output's levels, plus the float32 colours and the file's grid (1e-6).
double rounding(unsigned maxval) {
  return 0.5 / maxval + 1e-6;
}

double clamp01(double v);

// The largest difference of decoded values from the clamped reference (RGB, w pixels a row),
// and where it is.
struct Worst {
  double value = 0;
  std::string where;
};
Worst worst_difference(const std::vector<double>& got, const std::vector<double>& ref, int w) {
  Worst worst;
  for (size_t k = 0; k < ref.size() && k < got.size(); ++k) {
    const double d = std::abs(got[k] - clamp01(ref[k]));
    if (d <= worst.value) continue;
    worst.value = d;
    worst.where = "pixel (" + std::to_string(k / 3 % size_t(w)) + ", " +
                  std::to_string(k / 3 / size_t(w)) + ") channel " + std::to_string(k % 3) + ": " +
                  std::to_string(got[k]) + " vs " + std::to_string(ref[k]);
  }
  return worst;
}

double clamp01(double v) {
  return std::min(1.0, std::max(0.0, v));
}

struct Files {
  std::string dir, cpf;
};
// A fixture written to a .cpf.
Files forest_file(const forest::Forest& forest, const char* name) {
  Files f;
  f.dir = test::temp_dir();
  f.cpf = f.dir + "/" + name;
  forest::write_forest_file(forest, f.cpf);
  return f;
}
Files discs_file() {
  return forest_file(fixtures::fixture_discs(), "discs.cpf");
}
Files polygons_file() {
  return forest_file(test::polygon_forest(), "polygons.cpf");
}

TEST(RasterDrivers, PngDecodedByNetpbmMatchesTheExactPicture) {
  const Files f = polygons_file();
  const auto ref = reference(640, 480);
  for (int depth : {8, 16}) {
    const std::string png = f.dir + "/d" + std::to_string(depth) + ".png";
    const auto r =
        run_cli("draw " + f.cpf + " -o " + png + " --bit-depth " + std::to_string(depth));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(run_shell("pngcheck -q " + png).exit_code, 0);
    const auto dec = run_shell("pngtopnm " + png);
    ASSERT_EQ(dec.exit_code, 0);
    const Pnm p = parse_pnm(dec.out);
    ASSERT_EQ(p.width, 640);
    ASSERT_EQ(p.height, 480);
    EXPECT_EQ(p.maxval, depth == 16 ? 65535u : 255u);
    ASSERT_EQ(p.v.size(), ref.size());
    const Worst worst = worst_difference(p.v, ref, 640);
    EXPECT_LE(worst.value, rounding(p.maxval)) << worst.where;
  }
}

TEST(RasterDrivers, PnmKindsReadByNetpbm) {
  const Files f = polygons_file();
  const auto ref = reference(320, 240);
  for (const char* kind : {"ppm", "pgm", "pbm"}) {
    const std::string out = f.dir + "/d." + kind;
    const auto r = run_cli("draw " + f.cpf + " -o " + out + " --size 320x240");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto info = run_shell("pamfile " + out);
    ASSERT_EQ(info.exit_code, 0);
    EXPECT_NE(info.out.find("320 by 240"), std::string::npos) << info.out;
    // Convert everything to P6/P5 with netpbm itself, then compare.
    const auto dec = run_shell(
        std::string(kind) == "pbm" ? "pbmtopgm 1 1 " + out + " | pamdepth 255" : "pamtopnm " + out);
    ASSERT_EQ(dec.exit_code, 0);
    const Pnm p = parse_pnm(dec.out);
    ASSERT_EQ(p.width, 320);
    double worst = 0;
    int mismatched = 0;
    for (int i = 0; i < 320 * 240; ++i) {
      const double* c = &ref[3 * i];
      const double lum = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
      if (std::string(kind) == "ppm")
        for (int k = 0; k < 3; ++k)
          worst = std::max(worst, std::abs(p.v[3 * i + k] - clamp01(c[k])));
      else if (std::string(kind) == "pgm")
        worst = std::max(worst, std::abs(p.v[i] - clamp01(lum)));
      else
        mismatched += (p.v[i] < 0.5) != (lum < 0.5);  // pbmtopgm: black -> 0
    }
    EXPECT_LE(worst, rounding(255)) << kind;
    EXPECT_EQ(mismatched, 0) << kind;
  }
}

TEST(RasterDrivers, PwgReadByLibcups) {
  const Files f = polygons_file();
  const std::string out = f.dir + "/d.pwg";
  const auto r = run_cli("draw " + f.cpf + " -o " + out + " --page a5 --dpi 50 --margin 10");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const int fd = open(out.c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);
  cups_raster_t* ras = cupsRasterOpen(fd, CUPS_RASTER_READ);
  ASSERT_NE(ras, nullptr);
  cups_page_header2_t h;
  ASSERT_EQ(cupsRasterReadHeader2(ras, &h), 1u);
  EXPECT_STREQ(h.MediaClass, "PwgRaster");
  EXPECT_EQ(h.HWResolution[0], 50u);
  const int w = int(std::lround(148 / 25.4 * 50)), ht = int(std::lround(210 / 25.4 * 50));
  EXPECT_EQ(int(h.cupsWidth), w);
  EXPECT_EQ(int(h.cupsHeight), ht);
  EXPECT_EQ(h.cupsColorSpace, CUPS_CSPACE_SRGB);
  EXPECT_EQ(h.cupsBitsPerPixel, 24u);
  EXPECT_STREQ(h.cupsPageSizeName, "iso_a5_148x210mm");
  // The PWG fields beyond the raster: one page, the image box is the whole raster, the page
  // size in points is A5's (148 x 210 mm = 419.53 x 595.28 pt, rounded).
  EXPECT_EQ(h.cupsInteger[CUPS_RASTER_PWG_TotalPageCount], 1u);
  EXPECT_EQ(h.cupsInteger[CUPS_RASTER_PWG_ImageBoxLeft], 0u);
  EXPECT_EQ(h.cupsInteger[CUPS_RASTER_PWG_ImageBoxTop], 0u);
  EXPECT_EQ(int(h.cupsInteger[CUPS_RASTER_PWG_ImageBoxRight]), w);
  EXPECT_EQ(int(h.cupsInteger[CUPS_RASTER_PWG_ImageBoxBottom]), ht);
  EXPECT_EQ(h.PageSize[0], 420u);
  EXPECT_EQ(h.PageSize[1], 595u);
  EXPECT_EQ(h.cupsColorOrder, CUPS_ORDER_CHUNKED);
  // Reference: the page geometry (the image plane fitted inside the margins, centred), exact.
  const double margin = 10 / 25.4 * 50;
  const std::vector<double> ref = test::exact_polygon_picture(
      w, ht, std::min((w - 2 * margin) / 2.0, (ht - 2 * margin) / 1.5), w / 2.0, ht / 2.0);
  std::vector<unsigned char> line(h.cupsBytesPerLine);
  std::vector<double> got;
  for (int j = 0; j < ht; ++j) {
    ASSERT_EQ(cupsRasterReadPixels(ras, line.data(), h.cupsBytesPerLine), h.cupsBytesPerLine);
    for (int k = 0; k < 3 * w; ++k) got.push_back(line[k] / 255.0);
  }
  const Worst worst = worst_difference(got, ref, w);
  EXPECT_LE(worst.value, rounding(255)) << worst.where;
  EXPECT_EQ(cupsRasterReadHeader2(ras, &h), 0u);  // one page
  cupsRasterClose(ras);
  close(fd);
}

TEST(RasterDrivers, Pwg16BitReadByLibcups) {
  const Files f = polygons_file();
  const std::string out = f.dir + "/d16.pwg";
  const auto r = run_cli("draw " + f.cpf + " -o " + out + " --size 200x150 --bit-depth 16");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const int fd = open(out.c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);
  cups_raster_t* ras = cupsRasterOpen(fd, CUPS_RASTER_READ);
  cups_page_header2_t h;
  ASSERT_EQ(cupsRasterReadHeader2(ras, &h), 1u);
  EXPECT_EQ(h.cupsBitsPerColor, 16u);
  EXPECT_EQ(h.cupsBitsPerPixel, 48u);
  EXPECT_EQ(h.HWResolution[0], 300u);  // the driver's default
  const auto ref = reference(200, 150);
  std::vector<unsigned char> line(h.cupsBytesPerLine);
  std::vector<double> got;
  for (int j = 0; j < 150; ++j) {
    ASSERT_EQ(cupsRasterReadPixels(ras, line.data(), h.cupsBytesPerLine), h.cupsBytesPerLine);
    for (int k = 0; k < 600; ++k) {
      uint16_t v;  // libcups hands 16-bit samples over in host byte order
      std::memcpy(&v, &line[2 * k], 2);
      got.push_back(v / 65535.0);
    }
  }
  const Worst worst = worst_difference(got, ref, 200);
  EXPECT_LE(worst.value, rounding(65535)) << worst.where;
  cupsRasterClose(ras);
  close(fd);
}

TEST(RasterDrivers, PwgThroughRastertopdfAndPdftoppm) {
  const Files f = polygons_file();
  const std::string pwg = f.dir + "/d.pwg", pdf = f.dir + "/d.pdf";
  ASSERT_EQ(run_cli("draw " + f.cpf + " -o " + pwg + " --size 160x120 --dpi 72").exit_code, 0);
  const auto conv =
      run_shell("(/usr/lib/cups/filter/rastertopdf 1 user title 1 '' " + pwg + " > " + pdf + ")");
  ASSERT_EQ(conv.exit_code, 0) << conv.err;
  const auto ppm = run_shell("pdftoppm -r 72 " + pdf);
  ASSERT_EQ(ppm.exit_code, 0) << ppm.err;
  const Pnm p = parse_pnm(ppm.out);
  ASSERT_EQ(p.width, 160);
  ASSERT_EQ(p.height, 120);
  const auto ref = reference(160, 120);
  double sum = 0;
  for (size_t k = 0; k < ref.size(); ++k) sum += std::abs(p.v[k] - clamp01(ref[k]));
  // The PDF's image is resampled by poppler, so compare the mean difference only.
  EXPECT_LT(sum / ref.size(), 0.02);
}

TEST(RasterDrivers, StdoutNeedsADriverAndStreams) {
  const Files f = discs_file();
  EXPECT_EQ(run_cli("draw " + f.cpf + " -o -").exit_code, 2);
  const auto r = run_shell(std::string(CATOPTRIC_BINARY) + " draw " + f.cpf +
                           " -o - --driver pnm --pnm-kind pgm --size 64x48 | pamfile -");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("64 by 48"), std::string::npos) << r.out;
  // The forest from stdin (held in memory: stdin cannot seek), the picture to stdout.
  const auto piped = run_shell("cat " + f.cpf + " | " + std::string(CATOPTRIC_BINARY) +
                               " draw - -o - --driver png --size 64x48 | pngcheck -q -");
  EXPECT_EQ(piped.exit_code, 0) << piped.out << piped.err;
}

TEST(RasterDrivers, BadInputExitsTwoAndLeavesNoFile) {
  const Files f = discs_file();
  std::string bytes = test::read_file(f.cpf);
  test::write_file(f.dir + "/trunc.cpf", bytes.substr(0, bytes.size() - 10));
  struct Case {
    std::string args;
  } cases[] = {
      {"draw " + f.dir + "/trunc.cpf -o " + f.dir + "/o.png"},
      {"draw " + f.dir + "/missing.cpf -o " + f.dir + "/o.png"},
      {"draw " + f.cpf + " -o " + f.dir + "/o.png --bit-depth 12"},
      {"draw " + f.cpf + " -o " + f.dir + "/o.png --page a9"},
      {"draw " + f.cpf + " -o " + f.dir + "/o.png --page a4 --margin 200"},
      {"draw " + f.cpf + " -o " + f.dir + "/o.xyz"},
      {"draw " + f.cpf + " -o " + f.dir + "/o.png --driver nosuch"},
      {"info " + f.dir + "/trunc.cpf"},
  };
  for (const Case& c : cases) {
    const auto r = run_cli(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_FALSE(r.err.empty());
    EXPECT_FALSE(test::file_exists(f.dir + "/o.png")) << c.args;
    EXPECT_FALSE(test::file_exists(f.dir + "/o.xyz"));
  }
  const auto ls = run_shell("ls " + f.dir);
  EXPECT_EQ(ls.out.find(".tmp-"), std::string::npos) << ls.out;  // no temporaries left
}

TEST(RasterDrivers, InfoDumpAndDriverList) {
  const Files f = discs_file();
  const auto info = run_cli("info " + f.cpf);
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("image: 640x480"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("level 0: 3"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("level 1: 1"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("5 subdivision patches"), std::string::npos) << info.out;
  const auto dump = run_cli("dump " + f.cpf);
  ASSERT_EQ(dump.exit_code, 0);
  EXPECT_NE(dump.out.find("node 3: AC level 1 parent 2"), std::string::npos);
  EXPECT_NE(dump.out.find("subdivision: 5 patches"), std::string::npos);
  const auto list = run_cli("drivers");
  ASSERT_EQ(list.exit_code, 0);
  for (const char* name : {"png ", "pnm ", "pwg "}) {
    bool at_line_start = false;
    std::istringstream lines(list.out);
    for (std::string l; std::getline(lines, l);) at_line_start |= l.rfind(name, 0) == 0;
    EXPECT_TRUE(at_line_start) << name << "\n" << list.out;
  }
}

}  // namespace
}  // namespace catoptric::drivers
