// Commands and behaviours the other CLI tests do not reach: `build`'s error paths, the
// `accuracy` command's numbers, `render --method spa`, the .cpf bytes against the thread
// count, and a forest whose damage shows only in the middle of a draw.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstdio>
#include <regex>

#include "core/error.hpp"
#include "fixtures/forest_fixtures.hpp"
#include "forest/file/forest_file.hpp"
#include "forest/file/forest_source_file.hpp"
#include "methods/ctm/ctm_build.hpp"
#include "methods/ctm/forest_convert.hpp"
#include "methods/method_accuracy.hpp"
#include "methods/mpa/mpa.hpp"
#include "picture_check.hpp"
#include "scene/scene_load.hpp"
#include "test_support.hpp"

namespace catoptric {
namespace {

using test::file_exists;
using test::run_cli;
using test::run_shell;

const std::string kTwo = test::source_path("samples/two-spheres.json");

// No output and no temporary beside it.
void expect_nothing_left(const std::string& dir, const std::string& out, const std::string& what) {
  EXPECT_FALSE(file_exists(out)) << what;
  const auto ls = run_shell("ls -a " + dir);
  EXPECT_EQ(ls.out.find(".tmp-"), std::string::npos) << what << ": " << ls.out;
}

TEST(CliBuild, BadInputExitsTwoAndLeavesNoCpf) {
  const std::string dir = test::temp_dir(), out = dir + "/f.cpf";
  test::write_file(dir + "/typo.json", R"({"camera": {"eye": [0,0,5], "look_at": [0,0,0]},
    "spheres": [{"center": [0,0,0], "radious": 1, "color": [1,1,1]}]})");
  test::write_file(dir + "/touching.json", R"({"camera": {"eye": [0,0,9], "look_at": [0,0,0]},
    "spheres": [{"name": "A", "center": [-1,0,0], "radius": 1, "color": [1,1,1]},
                {"name": "B", "center": [1,0,0], "radius": 1, "color": [1,1,1]}]})");
  test::write_file(dir + "/broken.json", "{\"camera\": ");
  struct Case {
    std::string args, message;  // the message must contain this
  } cases[] = {
      {"build " + dir + "/typo.json -o " + out,
       dir + "/typo.json: $.spheres[0].radious: unknown field"},
      {"build " + dir + "/touching.json -o " + out, "A"},
      {"build " + dir + "/broken.json -o " + out, "malformed JSON"},
      {"build " + dir + "/missing.json -o " + out, "missing.json"},
      {"build " + kTwo + " -o " + out + " --depth 17", "--depth"},
      {"build " + kTwo + " -o " + out + " --tol -0.5", "--tol"},
      {"build " + kTwo + " -o " + out + " --threads -1", "--threads"},
      {"build " + kTwo + " -o " + out + " --size 12q", "--size"},
      {"build " + kTwo + " -o " + dir + "/no/such/dir/f.cpf", "no/such/dir"},
  };
  for (const Case& c : cases) {
    const auto r = run_cli(c.args + " -q");
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    expect_nothing_left(dir, out, c.args);
  }
}

// Issue 12: a build that cannot certify a region stops with exit 1 and names the string. The
// kaleidoscope has outlines that run into their mirror's limb at corners the smooth walk cannot
// resolve; without the lattice walk to fall back on (--lattice-cells 0) nothing can trace them.
// With it (the default) the build certifies every region and says how many took the lattice.
TEST(CliBuild, UncertifiedRegionExitsOneAndNamesTheString) {
  const std::string dir = test::temp_dir(), out = dir + "/k.cpf";
  const std::string kal = test::source_path("samples/kaleidoscope.json");
  const auto r = run_cli("build " + kal + " -o " + out + " --lattice-cells 0 -q");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.err, m, std::regex("kaleidoscope.json: cannot certify the region of (K[1-4](\\.K[1-4])+): (.+)")))
      << r.err;
  EXPECT_NE(m[3].str().find("walk"), std::string::npos) << r.err;
  expect_nothing_left(dir, out, "--lattice-cells 0");
  const auto ok = run_cli("build " + kal + " -o " + out);
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_TRUE(file_exists(out));
  // The level table's last column: regions with loops followed on the lattice.
  size_t lattice = 0;
  const std::regex row("\\n +[0-9]+( +[0-9]+){11} +([0-9]+)");
  for (std::sregex_iterator it(ok.err.begin(), ok.err.end(), row), end; it != end; ++it)
    lattice += std::stoul((*it)[2].str());
  EXPECT_GT(lattice, 0u) << ok.err;
}

// One number of the accuracy line, "mean 0.31/255" -> 0.31.
double printed(const std::string& line, const std::string& before, const std::string& after) {
  std::smatch m;
  if (!std::regex_search(line, m, std::regex(before + "([0-9.]+)" + after))) return NAN;
  return std::stod(m[1]);
}

TEST(CliAccuracy, PrintsTheMethodsDifferenceFromRtAndWritesTheDiff) {
  const std::string dir = test::temp_dir();
  const auto r = run_cli("accuracy " + kTwo + " --method mpa --size 128x96 --ref-spp 4 --diff " +
                         dir + "/d.png -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The same comparison computed here: mpa and rt --spp 4 in memory, and the oracle's metric.
  const Scene scene = load_scene_file(kTwo).scene;
  RenderRequest req;
  req.width = 128, req.height = 96;
  Image mpa(128, 96);
  render_mpa(scene, req, mpa);
  req.spp = 4;
  const Image& rt = test::rt_reference(scene, req);
  const oracle::BarCheck c = oracle::bar_check(mpa.rgb, rt.rgb);
  EXPECT_NE(r.out.find("mpa at 128x96 against rt --spp 4"), std::string::npos) << r.out;
  EXPECT_NEAR(printed(r.out, "mean ", "/255"), c.mean * 255, 0.0005 + 1e-9) << r.out;
  EXPECT_NEAR(printed(r.out, ", ", "% of pixels within 4/255"), c.within_4 * 100, 0.005 + 1e-9)
      << r.out;
  EXPECT_NEAR(printed(r.out, "max ", "/255"), c.max * 255, 0.05 + 1e-9) << r.out;
  EXPECT_NE(r.out.find(c.met() ? ": meets the bar" : ": MISSES the bar"), std::string::npos)
      << r.out;
  // The diff image: 8 |mpa - rt| per channel, clamped and quantised.
  const test::Picture d = test::decode_with_netpbm(dir + "/d.png");
  ASSERT_EQ(d.width, 128);
  ASSERT_EQ(d.height, 96);
  double worst = 0;
  for (size_t k = 0; k < d.v.size(); ++k) {
    const double want = std::min(
        1.0, 8 * std::abs(std::clamp(mpa.rgb[k], 0.0, 1.0) - std::clamp(rt.rgb[k], 0.0, 1.0)));
    worst = std::max(worst, std::abs(d.v[k] - want));
  }
  EXPECT_LE(worst, 0.5 / 255 + 1e-9);
}

TEST(CliAccuracy, SaysWhenAMethodMissesTheBarAndRefusesBadInput) {
  const std::string dir = test::temp_dir(), scene = dir + "/farther.json";
  test::write_file(scene, scene_to_json(test::farther_centre_in_front_scene()));
  const auto r =
      run_cli("accuracy " + scene + " --method mpa --order thesis --size 128 --ref-spp 4 -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(": MISSES the bar"), std::string::npos) << r.out;
  EXPECT_GT(printed(r.out, "mean ", "/255"), 1.0) << r.out;
  const auto bad = run_cli("accuracy " + kTwo + " --method magic --size 64 -q");
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_EQ(run_cli("accuracy " + dir + "/missing.json -q").exit_code, 2);
  EXPECT_EQ(run_cli("accuracy " + kTwo + " --size 64 --diff " + dir + "/d.xyz -q").exit_code, 2);
  EXPECT_FALSE(file_exists(dir + "/d.xyz"));
}

TEST(CliRender, SpaFromTheCommandLine) {
  const std::string dir = test::temp_dir();
  for (const char* scene : {"two-spheres", "orthographic"}) {
    const std::string json = test::source_path(std::string("samples/") + scene + ".json");
    const std::string out = dir + "/" + scene + ".png";
    const auto r = run_cli("render " + json + " --method spa -o " + out + " -q --size " +
                           (std::string(scene) == "two-spheres" ? "128x96" : "126x84"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(test::picture_against_oracle(out, json).met()) << scene;
  }
  // And its bad input: no file.
  const auto bad = run_cli("render " + kTwo + " --method spa -o " + dir + "/x.png --size 100x100");
  EXPECT_EQ(bad.exit_code, 2);
  expect_nothing_left(dir, dir + "/x.png", "spa with a bad size");
}

// `build --size WxH` builds for that size (docs/ctm.md, "The output's pixel and the
// tolerance"): with the raster's measuring below (16 pixels), its file drawn at that size is
// `render --method ctm --size WxH` byte for byte; and the molecule, drawn at a quarter of its
// scene's size, keeps fewer reflections than for its own size, since it prunes in the larger
// pixel.
TEST(CliBuild, SizeBuildsForThatSize) {
  const std::string dir = test::temp_dir();
  const std::string json = test::source_path("samples/molecule.json");
  ASSERT_EQ(run_cli("build " + json + " --size 256x160 --measure-below 16 -o " + dir + "/s.cpf -q").exit_code, 0);
  ASSERT_EQ(run_cli("draw " + dir + "/s.cpf --size 256x160 -o " + dir + "/s.ppm -q").exit_code, 0);
  ASSERT_EQ(run_cli("render " + json + " --method ctm --size 256x160 -o " + dir + "/r.ppm -q").exit_code, 0);
  EXPECT_TRUE(test::read_file(dir + "/s.ppm") == test::read_file(dir + "/r.ppm"));
  ASSERT_EQ(run_cli("build " + json + " --size 256x160 -o " + dir + "/small.cpf -q").exit_code, 0);
  ASSERT_EQ(run_cli("build " + json + " -o " + dir + "/own.cpf -q").exit_code, 0);
  const auto nodes = [&](const std::string& f) {
    const std::string text = run_cli("info " + dir + "/" + f).out;
    const size_t at = text.find("\nnodes: ");
    return at == std::string::npos ? 0L : std::stol(text.substr(at + 8));
  };
  EXPECT_GT(nodes("small.cpf"), 100);
  EXPECT_LT(nodes("small.cpf"), nodes("own.cpf") / 2);
}

TEST(CliBuild, CpfBytesDoNotDependOnTheThreadCount) {
  const std::string dir = test::temp_dir();
  const std::string json = test::source_path("samples/five-balls.json");
  std::string first;
  for (int threads : {1, 2, 3}) {
    const std::string out = dir + "/t" + std::to_string(threads) + ".cpf";
    const auto r = run_cli("build " + json + " -o " + out + " --depth 3 --threads " +
                           std::to_string(threads) + " -q");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string bytes = test::read_file(out);
    ASSERT_GT(bytes.size(), 1000u);
    if (first.empty())
      first = bytes;
    else
      EXPECT_TRUE(bytes == first) << threads << " threads: the file differs from 1 thread's";
  }
}

// `build` converts for the file alone (ForestUse::kFile: no trapezoids kept, no loop segments
// where the chains say it all, phong meshes as trees), and writes the same bytes as the whole
// forest a driver would draw, written by the same writer: a flat sample and a phong one.
TEST(CliBuild, CpfIsTheWholeForestsFile) {
  const std::string dir = test::temp_dir();
  for (const char* name : {"kaleidoscope", "phong-pair"}) {
    const std::string json = test::source_path(std::string("samples/") + name + ".json");
    const auto r = run_cli("build " + json + " -o " + dir + "/b.cpf -q");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Scene scene = load_scene_file(json).scene;
    forest::write_forest_file(ctm_to_forest(scene, ctm_build(scene, CtmOptions{}), 0, ForestUse::kDrawing),
                              dir + "/whole.cpf");
    const std::string built = test::read_file(dir + "/b.cpf"), whole = test::read_file(dir + "/whole.cpf");
    EXPECT_GT(built.size(), 1000u);
    EXPECT_TRUE(built == whole) << name;
  }
  test::run_shell("rm -rf '" + dir + "'");
}

// A forest drawn far larger than it was built for says so, with the --tol that would do;
// drawn at its own size it says nothing.
TEST(CliDraw, ForestDrawnBeyondItsToleranceWarns) {
  const std::string dir = test::temp_dir();
  const std::string json = test::source_path("samples/two-spheres.json");
  ASSERT_EQ(run_cli("build " + json + " -o " + dir + "/coarse.cpf --tol 0.01 -q").exit_code, 0);
  ASSERT_EQ(run_cli("build " + json + " -o " + dir + "/fine.cpf -q").exit_code, 0);
  // 0.01 of the height is 3.84 pixels at 384 rows.
  const auto coarse = run_cli("draw " + dir + "/coarse.cpf -o " + dir + "/c.png --size 512x384");
  EXPECT_EQ(coarse.exit_code, 0) << coarse.err;
  EXPECT_NE(coarse.err.find("warning: " + dir + "/coarse.cpf: built to a tolerance of 3.84 pixels"),
            std::string::npos) << coarse.err;
  EXPECT_NE(coarse.err.find("--tol 0.000651"), std::string::npos) << coarse.err;  // 1/4 / 384
  EXPECT_TRUE(test::file_exists(dir + "/c.png"));
  const auto fine = run_cli("draw " + dir + "/fine.cpf -o " + dir + "/f.png --size 512x384");
  EXPECT_EQ(fine.exit_code, 0) << fine.err;
  EXPECT_EQ(fine.err.find("warning"), std::string::npos) << fine.err;
  // -q: the same file, and nothing said.
  const auto quiet = run_cli("draw " + dir + "/coarse.cpf -o " + dir + "/q.png --size 512x384 -q");
  EXPECT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
  EXPECT_TRUE(test::read_file(dir + "/q.png") == test::read_file(dir + "/c.png"));
}

// ---- a forest damaged only in its last SUBP block, with every CRC made valid again ----

uint32_t get_u32(const std::string& s, size_t at) {
  uint32_t v = 0;
  for (int k = 0; k < 4; ++k) v |= uint32_t(uint8_t(s[at + k])) << (8 * k);
  return v;
}
void put_u32(std::string& s, size_t at, uint32_t v) {
  for (int k = 0; k < 4; ++k) s[at + k] = char((v >> (8 * k)) & 255);
}
uint32_t crc(const std::string& s, size_t at, size_t n) {
  return uint32_t(crc32(0, reinterpret_cast<const Bytef*>(s.data() + at), uInt(n)));
}

// The file's bytes (docs/forest-format.md) with one byte of the last SUBP block's compressed
// data changed, and the block's CRC, SUBP's section CRC and the table's CRC recomputed, so
// that everything a reader checks at open passes.
std::string damage_last_block(std::string f) {
  const uint32_t n = get_u32(f, 12);
  for (uint32_t k = 0; k < n; ++k) {
    const size_t e = 16 + 24 * k;
    if (f.substr(e, 4) != "SUBP") continue;
    const uint64_t off = get_u32(f, e + 8), len = get_u32(f, e + 16);
    uint64_t last = off;
    for (uint64_t b = off; b < off + len; b += 8 + get_u32(f, b)) last = b;
    const uint32_t blen = get_u32(f, last);
    f[last + 8 + blen / 2] = char(f[last + 8 + blen / 2] ^ 0x5a);
    put_u32(f, last + 4, crc(f, last + 8, blen));
    put_u32(f, e + 4, crc(f, off, len));
    put_u32(f, 16 + 24 * n, crc(f, 0, 16 + 24 * n));
    return f;
  }
  ADD_FAILURE() << "no SUBP section";
  return f;
}

TEST(CliDraw, DamageInALaterBlockFailsMidDrawAndLeavesNoFile) {
  const forest::Forest many = fixtures::fixture_many(400);  // 7 blocks, top of the page first
  const std::string bad = damage_last_block(forest::encode_forest(many));
  // Premise: the file opens and the top of the page reads; only a band at the bottom fails.
  {
    forest::FileForestSource src(forest::memory_bytes(bad), "bad.cpf");
    std::vector<forest::Patch> band;
    const double h = src.header().camera.half_height;
    src.subdivision_band(h - 0.05, h, band);
    EXPECT_FALSE(band.empty());
    EXPECT_THROW(src.subdivision_band(-h, -h + 0.05, band), InputError);
  }
  const std::string dir = test::temp_dir(), cpf = dir + "/bad.cpf";
  test::write_file(cpf, bad);
  for (const char* out : {"o.png", "o.pgm", "o.pwg", "o.svg"}) {
    const auto r = run_cli("draw " + cpf + " -o " + dir + "/" + out + " --size 1024x768");
    EXPECT_EQ(r.exit_code, 2) << out << ": " << r.err;
    EXPECT_EQ(r.err.find("catoptric: " + cpf + ": "), 0u) << r.err;  // names the file first
    expect_nothing_left(dir, dir + "/" + out, out);
  }
}

}  // namespace
}  // namespace catoptric
