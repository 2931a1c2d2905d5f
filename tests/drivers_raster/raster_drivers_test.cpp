// The raster drivers through the CLI, decoded by third-party tools (netpbm, pngcheck, libcups,
// rastertopdf + pdftoppm) and compared with the rasteriser's in-memory image.
#include <cups/raster.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <sstream>

#include "fixtures/forest_fixtures.hpp"
#include "forest/file/forest_file.hpp"
#include "forest/memory_forest_source.hpp"
#include "raster/band_render.hpp"
#include "test_support.hpp"

namespace catoptric::drivers {
namespace {

using namespace catoptric::raster;

using test::run_cli;
using test::run_shell;

// Reads a binary P6/P5 (maxval 255 or 65535) as written by netpbm tools; values in [0, 1].
struct Pnm {
  int w = 0, h = 0, channels = 0;
  unsigned maxval = 0;
  std::vector<double> v;
};
Pnm parse_pnm(const std::string& data) {
  Pnm p;
  std::istringstream in(data);
  std::string magic;
  in >> magic >> p.w >> p.h >> p.maxval;
  in.get();
  p.channels = magic == "P6" ? 3 : 1;
  const size_t n = size_t(p.w) * p.h * p.channels;
  const size_t bytes = p.maxval > 255 ? 2 : 1;
  const size_t at = size_t(in.tellg());
  if (data.size() < at + n * bytes) return Pnm{};
  for (size_t k = 0; k < n; ++k) {
    unsigned q = uint8_t(data[at + k * bytes]);
    if (bytes == 2) q = q << 8 | uint8_t(data[at + k * bytes + 1]);
    p.v.push_back(double(q) / p.maxval);
  }
  return p;
}

// The reference: the rasteriser's linear image of the forest at w x h (default page geometry).
std::vector<double> reference(const forest::Forest& f, int w, int h) {
  forest::MemoryForestSource src(f);
  RasterJob job;
  job.width = w, job.height = h;
  job.map = {std::min(w / (2 * f.camera.half_width), h / (2 * f.camera.half_height)), w / 2.0,
             h / 2.0};
  job.background = f.background;
  std::vector<double> img;
  render_bands(src, job, [&](int, int rows, const double* rgb) {
    img.insert(img.end(), rgb, rgb + size_t(rows) * w * 3);
  });
  return img;
}

double clamp01(double v) {
  return std::min(1.0, std::max(0.0, v));
}

struct Files {
  std::string dir, cpf;
};
// The fixture written to a .cpf. Drivers are compared with the rasteriser on the forest as the
// file holds it (coordinates on the file's grid, boundaries cut into x-monotone chains).
Files discs_file() {
  Files f;
  f.dir = test::temp_dir();
  f.cpf = f.dir + "/discs.cpf";
  forest::write_forest_file(fixtures::fixture_discs(), f.cpf);
  return f;
}

TEST(RasterDrivers, PngDecodedByNetpbmMatchesTheRasteriser) {
  const Files f = discs_file();
  for (int depth : {8, 16}) {
    const std::string png = f.dir + "/d" + std::to_string(depth) + ".png";
    const auto r =
        run_cli("draw " + f.cpf + " -o " + png + " --bit-depth " + std::to_string(depth));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(run_shell("pngcheck -q " + png).exit_code, 0);
    const auto dec = run_shell("pngtopnm " + png);
    ASSERT_EQ(dec.exit_code, 0);
    const Pnm p = parse_pnm(dec.out);
    ASSERT_EQ(p.w, 640);
    ASSERT_EQ(p.h, 480);
    EXPECT_EQ(p.maxval, depth == 16 ? 65535u : 255u);
    const auto ref = reference(forest::read_forest_file(f.cpf), 640, 480);
    double worst = 0;
    for (size_t k = 0; k < ref.size(); ++k)
      worst = std::max(worst, std::abs(p.v[k] - clamp01(ref[k])));
    EXPECT_LE(worst, 0.5 / p.maxval + 1e-9);  // only rounding
  }
}

TEST(RasterDrivers, PnmKindsReadByNetpbm) {
  const Files f = discs_file();
  const auto ref = reference(forest::read_forest_file(f.cpf), 320, 240);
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
    ASSERT_EQ(p.w, 320);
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
    EXPECT_LE(worst, 0.5 / 255 + 1e-9) << kind;
    EXPECT_EQ(mismatched, 0) << kind;
  }
}

TEST(RasterDrivers, PwgReadByLibcups) {
  const Files f = discs_file();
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
  // Reference: the same page geometry through the rasteriser.
  const forest::Forest forest = forest::read_forest_file(f.cpf);
  forest::MemoryForestSource src(forest);
  RasterJob job;
  job.width = w, job.height = ht;
  const double margin = 10 / 25.4 * 50;
  job.map = {std::min((w - 2 * margin) / 2.0, (ht - 2 * margin) / 1.5), w / 2.0, ht / 2.0};
  job.background = forest.background;
  std::vector<double> ref;
  render_bands(src, job, [&](int, int rows, const double* rgb) {
    ref.insert(ref.end(), rgb, rgb + size_t(rows) * w * 3);
  });
  std::vector<unsigned char> line(h.cupsBytesPerLine);
  double worst = 0;
  for (int j = 0; j < ht; ++j) {
    ASSERT_EQ(cupsRasterReadPixels(ras, line.data(), h.cupsBytesPerLine), h.cupsBytesPerLine);
    for (int k = 0; k < 3 * w; ++k)
      worst = std::max(worst, std::abs(line[k] / 255.0 - clamp01(ref[size_t(j) * 3 * w + k])));
  }
  EXPECT_LE(worst, 0.5 / 255 + 1e-9);
  EXPECT_EQ(cupsRasterReadHeader2(ras, &h), 0u);  // one page
  cupsRasterClose(ras);
  close(fd);
}

TEST(RasterDrivers, Pwg16BitReadByLibcups) {
  const Files f = discs_file();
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
  const auto ref = reference(forest::read_forest_file(f.cpf), 200, 150);
  std::vector<unsigned char> line(h.cupsBytesPerLine);
  double worst = 0;
  for (int j = 0; j < 150; ++j) {
    ASSERT_EQ(cupsRasterReadPixels(ras, line.data(), h.cupsBytesPerLine), h.cupsBytesPerLine);
    for (int k = 0; k < 600; ++k) {
      uint16_t v;  // libcups hands 16-bit samples over in host byte order
      std::memcpy(&v, &line[2 * k], 2);
      worst = std::max(worst, std::abs(v / 65535.0 - clamp01(ref[size_t(j) * 600 + k])));
    }
  }
  EXPECT_LE(worst, 0.5 / 65535 + 1e-9);
  cupsRasterClose(ras);
  close(fd);
}

TEST(RasterDrivers, PwgThroughRastertopdfAndPdftoppm) {
  const Files f = discs_file();
  const std::string pwg = f.dir + "/d.pwg", pdf = f.dir + "/d.pdf";
  ASSERT_EQ(run_cli("draw " + f.cpf + " -o " + pwg + " --size 160x120 --dpi 72").exit_code, 0);
  const auto conv =
      run_shell("(/usr/lib/cups/filter/rastertopdf 1 user title 1 '' " + pwg + " > " + pdf + ")");
  ASSERT_EQ(conv.exit_code, 0) << conv.err;
  const auto ppm = run_shell("pdftoppm -r 72 " + pdf);
  ASSERT_EQ(ppm.exit_code, 0) << ppm.err;
  const Pnm p = parse_pnm(ppm.out);
  ASSERT_EQ(p.w, 160);
  ASSERT_EQ(p.h, 120);
  const auto ref = reference(forest::read_forest_file(f.cpf), 160, 120);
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
