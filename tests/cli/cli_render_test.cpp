// The command line as users meet it: exit codes, messages, no partial output after an error.
#include <gtest/gtest.h>

#include <cstdio>
#include <tuple>

#include "test_support.hpp"

namespace catoptric {
namespace {

using test::file_exists;
using test::run_cli;
using test::source_path;

const std::string kTwo = source_path("samples/two-spheres.json");

TEST(CliRender, HelpEverywhere) {
  for (const char* cmd : {"--help", "render --help", "validate --help"}) {
    const auto r = run_cli(cmd);
    EXPECT_EQ(r.exit_code, 0) << cmd;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << cmd << ": " << r.out;
  }
  EXPECT_NE(run_cli("render --help").out.find("--spp"), std::string::npos);
}

TEST(CliRender, RendersPngAndPpmAtTheRequestedSize) {
  const std::string dir = test::temp_dir();
  auto r = run_cli("render " + kTwo + " -o " + dir + "/a.png --size 128x96 --spp 2 -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto check = test::run_shell("pngcheck " + dir + "/a.png");
  EXPECT_EQ(check.exit_code, 0) << check.out;
  EXPECT_NE(check.out.find("128x96, 24-bit RGB"), std::string::npos) << check.out;
  r = run_cli("render " + kTwo + " -o " + dir + "/a.ppm --size 128x96 --bit-depth 16 -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto info = test::run_shell("pamfile " + dir + "/a.ppm");
  EXPECT_NE(info.out.find("128 by 96"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("maxval 65535"), std::string::npos) << info.out;
}

// Every raster driver takes a method's rows: the same picture through png, ppm, pgm (decoded by
// netpbm, the grey by its own luminance formula from the PPM) and pwg (read by libcups' filter
// chain is tested in raster_drivers_test; here only that it is written).
TEST(CliRender, MethodRowsGoThroughEveryRasterDriver) {
  const std::string dir = test::temp_dir();
  for (const char* ext : {"png", "ppm", "pgm", "pwg"}) {
    const auto r =
        run_cli("render " + kTwo + " --method mpa -o " + dir + "/m." + ext + " --size 64x48 -q");
    ASSERT_EQ(r.exit_code, 0) << ext << ": " << r.err;
  }
  const auto png = test::run_shell("pngtopnm " + dir + "/m.png | pnmtoplainpnm");
  const auto ppm = test::run_shell("pnmtoplainpnm " + dir + "/m.ppm");
  ASSERT_EQ(png.exit_code, 0) << png.err;
  EXPECT_EQ(png.out, ppm.out);  // one quantiser, whichever file
  EXPECT_NE(test::run_shell("pamfile " + dir + "/m.pgm").out.find("64 by 48"), std::string::npos);
  EXPECT_EQ(test::run_shell("head -c 4 " + dir + "/m.pwg").out, "RaS2");
}

// The methods' own options come from the registry: each is offered, checked against its
// variants, and the old name of the thesis variants is gone.
TEST(CliRender, MethodOptionsComeFromTheRegistry) {
  const std::string help = run_cli("render --help").out;
  EXPECT_NE(help.find("--order"), std::string::npos) << help;
  EXPECT_NE(help.find("--z"), std::string::npos) << help;
  const std::string dir = test::temp_dir();
  for (const char* bad : {"--order seed", "--order magic", "--z seed"}) {
    const auto r = run_cli("render " + kTwo + " --method mpa -o " + dir + "/x.png -q " + bad);
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_FALSE(file_exists(dir + "/x.png")) << bad;
  }
  EXPECT_NE(run_cli("accuracy --help").out.find("--order"), std::string::npos);
}

TEST(CliRender, BadInputExitsTwoAndLeavesNoFile) {
  const std::string dir = test::temp_dir();
  const std::string out = dir + "/out.png";
  test::write_file(dir + "/bad.json", R"({"camera": {"eye": [0,0,5], "look_at": [0,0,0]},
    "spheres": [{"center": [0,0,0], "radious": 1, "color": [1,1,1]}]})");
  auto r = run_cli("render " + dir + "/bad.json -o " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir + "/bad.json: $.spheres[0].radious: unknown field"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(out));
  // A size that changes the aspect ratio by more than a pixel.
  r = run_cli("render " + kTwo + " -o " + out + " --size 100x100");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("aspect"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(out));
  // Within one pixel is fine: 1024x768 is 4:3, so 101x76 (101.33) passes, 103x76 does not.
  EXPECT_EQ(run_cli("render " + kTwo + " -o " + out + " --size 101x76 -q").exit_code, 0);
  EXPECT_EQ(run_cli("render " + kTwo + " -o " + dir + "/x.png --size 103x76").exit_code, 2);
  EXPECT_FALSE(file_exists(dir + "/x.png"));
  // Unknown extension, method, out-of-range option, missing file.
  EXPECT_EQ(run_cli("render " + kTwo + " -o " + dir + "/x.tiff").exit_code, 2);
  EXPECT_EQ(run_cli("render " + kTwo + " -o " + dir + "/x.png --method magic").exit_code, 2);
  EXPECT_EQ(run_cli("render " + kTwo + " -o " + dir + "/x.png --spp 0").exit_code, 2);
  EXPECT_EQ(run_cli("render " + kTwo + " -o " + dir + "/x.png --depth 17").exit_code, 2);
  EXPECT_EQ(run_cli("render " + kTwo + " -o " + dir + "/x.png --bit-depth 12").exit_code, 2);
  r = run_cli("render " + dir + "/missing.json -o " + dir + "/x.png");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing.json: cannot open"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(dir + "/x.png"));
  // An unwritable destination is reported, not crashed on.
  r = run_cli("render " + kTwo + " -o /nonexistent-dir/x.png -q");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent-dir/x.png"), std::string::npos) << r.err;
  // No temporary files left beside the outputs either.
  const auto ls = test::run_shell("ls " + dir);
  EXPECT_EQ(ls.out.find("tmp"), std::string::npos) << ls.out;
}

TEST(CliRender, ExistingFileSurvivesAFailedRender) {
  const std::string dir = test::temp_dir();
  test::write_file(dir + "/keep.png", "precious");
  EXPECT_EQ(run_cli("render " + kTwo + " -o " + dir + "/keep.png --size 7x7").exit_code, 2);
  EXPECT_EQ(test::read_file(dir + "/keep.png"), "precious");
}

TEST(CliRender, StdinAndStdout) {
  const auto r = test::run_shell("cat " + kTwo + " | " + std::string(CATOPTRIC_BINARY) +
                                 " render - -o - --size 40x30 -q | pamfile");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("40 by 30"), std::string::npos) << r.out;
}

TEST(CliValidate, SummaryOrErrors) {
  auto r = run_cli("validate " + kTwo);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("ok: 2 spheres"), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
  const std::string dir = test::temp_dir();
  test::write_file(dir + "/t.json", R"({"camera": {"eye": [0,0,5], "look_at": [0,0,0]},
    "spheres": [{"name": "A", "center": [0,0,0], "radius": 1, "color": [1,1,1]},
                {"name": "B", "center": [1.5,0,0], "radius": 1, "color": [1,1,1]}]})");
  r = run_cli("validate " + dir + "/t.json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("\"A\""), std::string::npos);
  EXPECT_NE(r.err.find("intersect"), std::string::npos) << r.err;
}

TEST(CliValidate, EverySampleIsValid) {
  for (const char* s : {"two-spheres", "five-balls", "kaleidoscope", "molecule", "orthographic", "phong-pair"}) {
    const auto r = run_cli("validate " + source_path(std::string("samples/") + s + ".json"));
    EXPECT_EQ(r.exit_code, 0) << s << ": " << r.err;
    EXPECT_EQ(r.err, "") << s;  // no warnings either
  }
}

}  // namespace
}  // namespace catoptric

namespace catoptric {
namespace {

// `render` straight to a driver's format: the CTM's forest drawn in one go, read back by
// third-party tools.
TEST(CliRender, BuildsAndDrawsThroughDriversInOneGo) {
  const std::string dir = test::temp_dir();
  const std::string scene = test::source_path("samples/two-spheres.json");
  ASSERT_EQ(run_cli("render " + scene + " -o " + dir + "/a.pdf -q").exit_code, 0);
  EXPECT_EQ(test::run_shell("qpdf --check " + dir + "/a.pdf").exit_code, 0);
  ASSERT_EQ(run_cli("render " + scene + " -o " + dir + "/a.svg -q").exit_code, 0);
  EXPECT_EQ(test::run_shell("xmllint --noout " + dir + "/a.svg").exit_code, 0);
  ASSERT_EQ(run_cli("render " + scene + " -o " + dir + "/a.pgm --size 64x48 -q").exit_code, 0);
  EXPECT_NE(test::run_shell("pamfile " + dir + "/a.pgm").out.find("64 by 48"), std::string::npos);
  // The ray tracer cannot make a vector file; stdout needs a driver name.
  const auto r = run_cli("render " + scene + " -o " + dir + "/b.pdf --method rt");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--method ctm"), std::string::npos) << r.err;
  EXPECT_FALSE(test::file_exists(dir + "/b.pdf"));
  EXPECT_EQ(run_cli("render " + scene + " -o " + dir + "/c.xyz").exit_code, 2);
  EXPECT_FALSE(test::file_exists(dir + "/c.xyz"));
}

// `render` to a vector format holds the forest with its phong meshes compact (ForestUse::kVector),
// as `draw` reads a file: the svg and pdf-haru files are those of `build` then `draw`, byte for
// byte.
TEST(CliRender, VectorFilesInOneGoAreThoseOfBuildThenDraw) {
  const std::string dir = test::temp_dir();
  const std::string scene = test::source_path("samples/phong-pair.json");
  ASSERT_EQ(run_cli("build " + scene + " -o " + dir + "/p.cpf -q").exit_code, 0);
  for (const char* driver : {"svg", "pdf-haru"}) {
    const std::string ext = std::string(driver) == "svg" ? ".svg" : ".pdf";
    const std::string one = dir + "/one" + ext, two = dir + "/two" + ext;
    ASSERT_EQ(run_cli("render " + scene + " -o " + one + " --driver " + driver + " -q").exit_code, 0);
    ASSERT_EQ(run_cli("draw " + dir + "/p.cpf -o " + two + " --driver " + driver + " -q").exit_code, 0);
    const std::string a = test::read_file(one), b = test::read_file(two);
    EXPECT_GT(a.size(), 1000u);
    EXPECT_TRUE(a == b) << driver;
  }
  test::run_shell("rm -rf '" + dir + "'");
}

// `render --method ctm --flat-estimates` reaches the raster: a phong protein's limb estimates
// come out flat (another picture), and a flat scene's, whose mirrors have no field to blend
// over, are the same either way.
TEST(CliRender, FlatEstimatesReachTheCtmsRaster) {
  const std::string dir = test::temp_dir();
  for (const auto& [scene, size, same] :
       {std::tuple{test::source_path("samples/3al1.pdb"), "160x102", false},
        std::tuple{test::source_path("samples/five-balls.json"), "128x128", true}}) {
    const std::string cmd = "render '" + scene + "' --method ctm --size " + size + " -q -o ";
    ASSERT_EQ(run_cli(cmd + dir + "/blended.ppm").exit_code, 0);
    ASSERT_EQ(run_cli(cmd + dir + "/flat.ppm --flat-estimates").exit_code, 0);
    const std::string a = test::read_file(dir + "/blended.ppm"),
                      b = test::read_file(dir + "/flat.ppm");
    EXPECT_GT(a.size(), 1000u);
    EXPECT_EQ(a == b, same) << scene;
  }
  test::run_shell("rm -rf '" + dir + "'");
}

}  // namespace
}  // namespace catoptric
