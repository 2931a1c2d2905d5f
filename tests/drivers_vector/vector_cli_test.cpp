// The vector drivers through `catoptric draw`: chosen by extension (pdf -> Cairo, svg, hpgl,
// plt, hgl) or by --driver, each output accepted by its third-party checker.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "drivers_vector/vector_test_support.hpp"
#include "fixtures/forest_fixtures.hpp"
#include "forest/file/forest_file.hpp"
#include "test_support.hpp"

namespace catoptric::test {
namespace {

TEST(VectorCli, DrawPicksVectorDriversByExtension) {
  const std::string dir = temp_dir();
  const std::string cpf = dir + "/discs.cpf";
  forest::write_forest_file(fixtures::fixture_discs(), cpf);
  struct Want {
    const char* out;
    const char* extra;
    const char* check;   // shell command on the output; must exit 0
    const char* marker;  // text the file must contain
  };
  const Want wants[] = {
      {"a.pdf", "", "qpdf --check", "cairo"},  // Cairo's producer string: the default driver
      {"b.pdf", "--driver pdf-haru", "qpdf --check", "Haru"},
      {"c.svg", "--outlines", "xmllint --noout", "stroke=\"#000000\""},
      {"d.plt", "", "sh -c \"hp2xx -m png -f /dev/null \\\"\\$0\\\" 2>&1 | grep -q 'ignored: 0'\"",
       "SP2;"},
      {"e.hgl", "--hpgl2 --hatch",
       "sh -c \"hp2xx -m png -f /dev/null \\\"\\$0\\\" 2>&1 | grep -q 'ignored: 0'\"", "BZ"},
  };
  for (const Want& w : wants) {
    SCOPED_TRACE(w.out);
    const std::string out = dir + "/" + w.out;
    const RunResult r = run_cli("draw '" + cpf + "' -o '" + out + "' " + w.extra);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const RunResult c = run_shell(std::string(w.check) + " '" + out + "'");
    EXPECT_EQ(c.exit_code, 0) << c.out << c.err;
    EXPECT_NE(read_file(out).find(w.marker), std::string::npos);
  }
}

TEST(VectorCli, BadPageIsInputErrorAndLeavesNoFile) {
  const std::string dir = temp_dir();
  const std::string cpf = dir + "/discs.cpf";
  forest::write_forest_file(fixtures::fixture_discs(), cpf);
  for (const char* out : {"x.pdf", "x.svg", "x.hpgl"}) {
    const RunResult r = run_cli("draw '" + cpf + "' -o '" + dir + "/" + out + "' --page b9");
    EXPECT_EQ(r.exit_code, 2) << out << ": " << r.err;
    EXPECT_NE(r.err.find("--page"), std::string::npos) << r.err;
    EXPECT_FALSE(file_exists(dir + "/" + out));
  }
}

// Real forests from the CTM of every sample (flat and phong; 4:3 and square pictures fitted
// into a square device, so the page outside the picture is tested too): each vector file passes
// its checker and its raster is within 2/255 of the PNG driver's; hp2xx reads every command.
// The printer streams too: PPM through netpbm, PWG Raster through CUPS's rastertopdf and
// poppler (which resamples the page image, hence the same 2/255).
// The molecule is built to depth 1 (its full forest takes a minute and a half to build).
TEST(VectorCli, CtmSamplesMatchThePngDriver) {
  const std::string dir = temp_dir();
  const std::pair<const char*, const char*> samples[] = {
      {"two-spheres", ""},  {"phong-pair", ""},   {"five-balls", ""},
      {"orthographic", ""}, {"kaleidoscope", ""}, {"molecule", " --depth 1"}};
  for (const auto& [scene, build_args] : samples) {
    SCOPED_TRACE(scene);
    const std::string cpf = dir + "/" + scene + ".cpf";
    ASSERT_EQ(run_cli("build '" + source_path(std::string("samples/") + scene + ".json") +
                      "' -o '" + cpf + "' -q" + build_args)
                  .exit_code,
              0);
    auto draw = [&](const std::string& out, const std::string& extra) {
      const RunResult r = run_cli("draw '" + cpf + "' -o '" + dir + "/" + out + "' " + extra);
      EXPECT_EQ(r.exit_code, 0) << out << ": " << r.err;
      return dir + "/" + out;
    };
    // The encoding is compact (issue 4): the forest of the regions of at least one output pixel
    // (no pruning budget: --prune-budget 255, as before the budget) is smaller than the PNG of
    // its picture at 1024 x 1024. With the default budget the forest also holds every smaller
    // reflection that would change a pixel by more than 4/255, and the kaleidoscope's and the
    // molecule's are then larger than their PNGs (docs/forest-format.md gives both sizes).
    const std::string lean = dir + "/" + scene + "-lean.cpf";
    ASSERT_EQ(run_cli("build '" + source_path(std::string("samples/") + scene + ".json") + "' -o '" + lean +
                      "' -q --prune-budget 255" + build_args)
                  .exit_code,
              0);
    const std::string big = draw("size.png", "--size 1024x1024");
    EXPECT_LT(std::filesystem::file_size(lean), std::filesystem::file_size(big));
    std::printf("  %s: forest %ju bytes (%ju with the default pruning budget), 1024x1024 PNG %ju bytes\n", scene,
                uintmax_t(std::filesystem::file_size(lean)), uintmax_t(std::filesystem::file_size(cpf)),
                uintmax_t(std::filesystem::file_size(big)));
    const Image ref = read_image(draw("ref.png", "--size 256x256"));
    for (const char* driver : {"pdf", "pdf-haru"}) {
      const std::string pdf =
          draw(std::string(driver) + ".pdf", std::string("--size 256x256 --driver ") + driver);
      EXPECT_EQ(run_shell("qpdf --check '" + pdf + "'").exit_code, 0) << driver;
      ASSERT_EQ(run_shell("pdftoppm -png -singlefile -r 72 -scale-to-x 256 -scale-to-y 256 '" +
                          pdf + "' '" + pdf + "'")
                    .exit_code,
                0);
      const double mad = mean_abs_difference(read_image(pdf + ".png"), ref);
      EXPECT_LE(mad, 2.0 / 255) << driver << ": " << mad * 255 << "/255";
      std::printf("  %s %s: mean abs difference %.3f/255\n", scene, driver, mad * 255);
    }
    const std::string svg = draw("x.svg", "--size 256x256");
    EXPECT_EQ(run_shell("xmllint --noout '" + svg + "'").exit_code, 0);
    ASSERT_EQ(run_shell("rsvg-convert -w 256 -h 256 -o '" + svg + ".png' '" + svg + "'").exit_code,
              0);
    const double mad = mean_abs_difference(read_image(svg + ".png"), ref);
    EXPECT_LE(mad, 2.0 / 255) << "svg: " << mad * 255 << "/255";
    std::printf("  %s svg: mean abs difference %.3f/255\n", scene, mad * 255);
    // The scanline printer streams, read back by netpbm and by CUPS's rastertopdf + poppler.
    const std::string ppm = draw("x.ppm", "--size 256x256");
    EXPECT_EQ(run_shell("pamfile '" + ppm + "'").exit_code, 0);
    const RunResult png = run_shell("pnmtopng '" + ppm + "'");
    ASSERT_EQ(png.exit_code, 0) << png.err;
    write_file(ppm + ".png", png.out);
    EXPECT_LE(mean_abs_difference(read_image(ppm + ".png"), ref), 0.5 / 255) << "pnm";
    const std::string pwg = draw("x.pwg", "--size 256x256 --dpi 72");
    ASSERT_EQ(
        run_shell("/usr/lib/cups/filter/rastertopdf 1 user title 1 '' '" + pwg + "' > '" + pwg +
                  ".pdf' && pdftoppm -png -singlefile -r 72 '" + pwg + ".pdf' '" + pwg + "'")
            .exit_code,
        0);
    const double pwg_mad = mean_abs_difference(read_image(pwg + ".png"), ref);
    EXPECT_LE(pwg_mad, 2.0 / 255) << "pwg: " << pwg_mad * 255 << "/255";
    std::printf("  %s pwg: mean abs difference %.3f/255\n", scene, pwg_mad * 255);
    const std::string plt = draw("x.plt", "");
    const RunResult h = run_shell("hp2xx -m png -f '" + plt + ".png' '" + plt + "'");
    EXPECT_EQ(h.exit_code, 0);
    EXPECT_NE(h.err.find("HPGL command(s) ignored: 0"), std::string::npos) << h.err;
  }
}

TEST(VectorCli, HpglRefusesPixelSize) {
  const std::string dir = temp_dir();
  const std::string cpf = dir + "/discs.cpf";
  forest::write_forest_file(fixtures::fixture_discs(), cpf);
  const RunResult r = run_cli("draw '" + cpf + "' -o '" + dir + "/x.plt' --size 640x480");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--size"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(dir + "/x.plt"));
}

}  // namespace
}  // namespace catoptric::test
