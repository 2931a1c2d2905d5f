// Phong fields in the vector files (docs/drivers.md, "Phong fields"): what the files contain,
// checked by third-party tools (qpdf, xmllint), and the field tiles' accuracy against the field
// they were fitted to.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <regex>

#include "common/field_tiles.hpp"
#include "common/paint_plan.hpp"
#include "drivers_vector/vector_test_support.hpp"
#include "forest/file/forest_file.hpp"
#include "forest/file/forest_source_file.hpp"
#include "io/output_file.hpp"
#include "methods/ctm/ctm_build.hpp"
#include "methods/ctm/forest_convert.hpp"
#include "scene/scene_load.hpp"

namespace catoptric::test {
namespace {

const forest::Forest& phong_pair() {
  static const forest::Forest f = [] {
    const Scene s = load_scene_file(source_path("samples/phong-pair.json")).scene;
    return ctm_to_forest(s, ctm_build(s, CtmOptions{}));
  }();
  return f;
}

// The phong pair drawn by `driver` at w x h into a fresh directory; the file's path.
std::string draw_phong_pair(const std::string& driver, int w, int h, const std::string& ext,
                            bool pdf_fast_cells = false) {
  const std::string path = temp_dir() + "/p." + ext;
  drivers::DriverOptions o;
  o.width_px = w, o.height_px = h;
  o.pdf_fast_cells = pdf_fast_cells;
  run_driver(driver, phong_pair(), o, path);
  if (ext == "pdf") {
    const RunResult check = run_shell("qpdf --check '" + path + "'");
    EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  }
  return path;
}

size_t count(const std::string& text, const std::regex& re) {
  return size_t(
      std::distance(std::sregex_iterator(text.begin(), text.end(), re), std::sregex_iterator()));
}

TEST(VectorPhongFiles, PdfHasOneFunctionShadingPerNodeAndNoMeshOrImage) {
  for (const bool fast : {false, true}) {
    const std::string path = draw_phong_pair("pdf", 640, 480, "pdf", fast);
    const RunResult qdf =
        run_shell("qpdf --qdf --object-streams=disable '" + path + "' '" + path + ".qdf'");
    ASSERT_EQ(qdf.exit_code, 0) << qdf.err;
    const std::string text = read_file(path + ".qdf");
    const size_t nodes = phong_pair().nodes.size();
    EXPECT_EQ(count(text, std::regex("/ShadingType 1\\b")), nodes);
    EXPECT_EQ(count(text, std::regex("/FunctionType 4\\b")), nodes);
    EXPECT_EQ(count(text, std::regex("/ShadingType [2-7]\\b")), 0u) << "a placeholder mesh was left";
    EXPECT_EQ(text.find("/Image"), std::string::npos);
    // The fast cells (--pdf-fast-cells, docs/drivers.md): one-unit squares painted flat over the
    // shadings where the field changes by more than 6/255 across a unit, 3 822 of them here
    // (41 KB of the file; without them it is 10 KB).
    const size_t squares = count(text, std::regex("\\b\\d+ \\d+ 1 1 re f\\b"));
    if (fast) {
      EXPECT_GT(squares, 3000u);
      EXPECT_LT(squares, 5000u);
      EXPECT_LT(read_file(path).size(), 60000u);
    } else {
      EXPECT_EQ(squares, 0u);
      EXPECT_LT(read_file(path).size(), 20000u);
    }
  }
}

// A shape that encloses nothing on the page (here a loop along a horizontal line and back):
// Cairo writes no fill for it, so the pdf driver must not count a placeholder for it either
// (the placeholders are matched to Cairo's fills in order). Found on the 76 000-node gallery
// forest of 3AL1, where the driver stopped with "63468 pattern fills for 63470 phong shapes".
TEST(VectorPhongFiles, PdfSkipsAShapeThatEnclosesNothing) {
  forest::Forest f = phong_pair();
  ASSERT_FALSE(f.chains.empty());
  forest::Node n;
  n.parent = 0;
  n.level = 1;
  n.string = {1, f.nodes[0].string[0]};
  f.nodes.push_back(n);
  const uint32_t node = uint32_t(f.nodes.size() - 1);
  forest::Patch p;
  p.node = node;
  // A horizontal segment inside the picture, there and back: its box has no height.
  const double y = 0.1 * f.camera.half_height, x0 = -0.2 * f.camera.half_width, x1 = 0.3 * f.camera.half_width;
  f.chains.push_back({{{{x0, y}, {x0 + (x1 - x0) / 3, y}, {x0 + 2 * (x1 - x0) / 3, y}, {x1, y}}}});
  const uint32_t chain = uint32_t(f.chains.size() - 1);
  forest::Loop loop;
  loop.chains = {{chain, false}, {chain, true}};
  loop.segments = forest::assemble_loop(f.chains, loop.chains);
  p.boundary = {loop};
  p.colour.constant = {0.5, 0.5, 0.5};
  forest::fit_box_to_geometry(p);
  f.additive.push_back(p);
  f.subdivision.push_back(p);
  const drivers::PaintPlan plan = drivers::paint_plan(f, true);
  ASSERT_TRUE(plan.painter) << plan.why_per_cell;
  ASSERT_TRUE(plan.phong);
  const std::string path = temp_dir() + "/empty-shape.pdf";
  drivers::DriverOptions o;
  o.width_px = 640, o.height_px = 480;
  run_driver("pdf", f, o, path);
  const RunResult check = run_shell("qpdf --check '" + path + "'");
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
}

TEST(VectorPhongFiles, SvgIsMaskedGradientTilesAndValid) {
  const std::string path = draw_phong_pair("svg", 640, 480, "svg");
  const RunResult lint = run_shell("xmllint --noout '" + path + "'");
  EXPECT_EQ(lint.exit_code, 0) << lint.err;
  const std::string text = read_file(path);
  EXPECT_EQ(count(text, std::regex("<mask id=\"[^\"]*\" mask-type=\"alpha\"")),
            phong_pair().nodes.size());
  const size_t gradients = count(text, std::regex("<linearGradient ")),
               rects = count(text, std::regex("<rect x="));
  EXPECT_GT(gradients, 100u);
  EXPECT_EQ(rects, gradients + 1);  // and the picture's clip rectangle
  EXPECT_EQ(text.find("<image"), std::string::npos);
}

// The vector drivers read a file's phong meshes compact (ForestSource::forest_compact) and
// expand a cell's mesh only where they paint it (the per-cell plan: here a forest without its
// shading model, as a version 3 file is). Their files are the same as from the whole forest in
// memory, byte for byte (pdf: but for Cairo's creation date and file ID, so its pages are
// compared through qpdf's uncompressed form without those lines).
TEST(VectorPhongFiles, CompactMeshesGiveTheSameFiles) {
  const std::string dir = temp_dir();
  for (bool shading : {true, false}) {
    forest::Forest f = phong_pair();
    if (!shading) f.shading.reset();
    const std::string cpf = dir + "/p.cpf";
    forest::write_forest_file(f, cpf);
    const forest::Forest whole = forest::read_forest_file(cpf);
    for (const char* driver : {"svg", "pdf-haru", "pdf", "hpgl"}) {
      drivers::DriverOptions o;
      if (std::string(driver) == "hpgl")
        o.page = "a4";
      else
        o.width_px = 320, o.height_px = 240;
      const std::string ext = std::string(driver) == "svg" ? ".svg" : std::string(driver) == "hpgl" ? ".plt" : ".pdf";
      const std::string from_memory = dir + "/m" + ext, from_file = dir + "/f" + ext;
      run_driver(driver, whole, o, from_memory);
      {
        forest::FileForestSource source(cpf);
        OutputFile out(from_file);
        drivers::find_driver(driver)->draw(source, o, out);
        out.commit();
      }
      std::string a = read_file(from_memory), b = read_file(from_file);
      if (std::string(driver) == "pdf") {
        const std::string strip = "qpdf --qdf --object-streams=disable '%s' - | grep -av 'CreationDate\\|/ID \\['";
        char cmd[512];
        std::snprintf(cmd, sizeof cmd, strip.c_str(), from_memory.c_str());
        a = run_shell(cmd).out;
        std::snprintf(cmd, sizeof cmd, strip.c_str(), from_file.c_str());
        b = run_shell(cmd).out;
        EXPECT_GT(a.size(), 1000u);
      }
      EXPECT_TRUE(a == b) << driver << (shading ? "" : " without the shading model");
    }
  }
  run_shell("rm -rf '" + dir + "'");
}

TEST(VectorPhongFiles, HaruStreamsAreCompressedAndPassQpdf) {
  const std::string raw_path = draw_phong_pair("pdf-haru", 320, 240, "pdf");
  const std::string raw = read_file(raw_path);
  size_t streams = 0, flate = 0;
  for (size_t at = 0; (at = raw.find("\nstream", at)) != std::string::npos; ++at) ++streams;
  for (size_t at = 0; (at = raw.find("/FlateDecode", at)) != std::string::npos; ++at) ++flate;
  EXPECT_EQ(flate, streams);
}

// A field with a sharp highlight and a limb-like edge, on a disc-shaped mask.
forest::Colour test_field(double x, double y) {
  const double r2 = ((x - 40) * (x - 40) + (y - 30) * (y - 30)) / 400,
               d = std::hypot(x - 50, y - 50) / 45;
  const double diffuse = 0.8 * std::sqrt(std::max(0.0, 1 - std::min(1.0, d * d)));
  return {0.1 + diffuse * 0.8 + 0.5 * std::exp(-r2), 0.05 + diffuse * 0.25 + 0.5 * std::exp(-r2),
          0.05 + diffuse * 0.2};
}

// forest_fuzz's find (fuzz/corpus/forest_fuzz/regress-one-unit-tile-*.cpf): a tile split down to
// one device unit sampled itself at 0 / 0 (n - 1 = 0 samples apart), and the NaN position was
// converted to an integer (undefined; UBSan). A field with a step no larger tile can follow
// forces such tiles; each must come out with a colour of the field's range (under a sanitizer
// build, without the undefined conversion).
TEST(VectorFieldTiles, OneUnitTilesAreFittedWithoutNaN) {
  drivers::TileMask mask;
  mask.x0 = 0, mask.y0 = 0, mask.w = 8, mask.h = 8;
  mask.coverage.assign(64, 1.0);
  auto step = [](double x, double y) {
    const double v = (int(std::floor(x)) + int(std::floor(y))) % 2 ? 0.9 : 0.1;
    return forest::Colour{v, v, v};
  };
  drivers::TileOptions o;
  o.max_stops = 1, o.min_size = 1, o.max_size = 8;
  const std::vector<drivers::GradientTile> tiles = drivers::gradient_tiles(step, mask, o);
  size_t unit = 0;
  for (const drivers::GradientTile& t : tiles) {
    if (t.x1 - t.x0 != 1) continue;
    ++unit;
    const forest::Colour c = drivers::tile_colour(t, (t.x0 + t.x1) / 2, (t.y0 + t.y1) / 2);
    EXPECT_TRUE(c.r >= 0.1 && c.r <= 0.9) << "tile at " << t.x0 << "," << t.y0 << ": " << c.r;
  }
  EXPECT_EQ(unit, 64u);
}

TEST(VectorFieldTiles, EveryCoveredCellIsWithinTheTolerance) {
  drivers::TileMask mask;
  mask.x0 = 0, mask.y0 = 0, mask.w = 100, mask.h = 100;
  for (int j = 0; j < 100; ++j)
    for (int i = 0; i < 100; ++i)
      mask.coverage.push_back(std::hypot(i + 0.5 - 50, j + 0.5 - 50) < 44 ? 1.0 : 0.0);
  for (int stops : {8, 1}) {
    drivers::TileOptions o;
    o.max_stops = stops, o.min_size = 1, o.tolerance = 2.0 / 255;
    const std::vector<drivers::GradientTile> tiles = drivers::gradient_tiles(test_field, mask, o);
    double worst = 0;
    size_t covered = 0;
    for (int j = 0; j < 100; ++j)
      for (int i = 0; i < 100; ++i) {
        if (mask.coverage[size_t(j) * 100 + size_t(i)] <= 0) continue;
        const double x = i + 0.5, y = j + 0.5;
        // The last tile containing the cell is the one seen (the driver draws them in order).
        const drivers::GradientTile* seen = nullptr;
        for (const drivers::GradientTile& t : tiles)
          if (x > t.x0 && x < t.x1 && y > t.y0 && y < t.y1) seen = &t;
        ASSERT_NE(seen, nullptr) << "cell " << i << "," << j << " has no tile";
        ++covered;
        const forest::Colour c = drivers::tile_colour(*seen, x, y), f = test_field(x, y);
        worst = std::max({worst, std::abs(c.r - f.r), std::abs(c.g - f.g), std::abs(c.b - f.b)});
      }
    std::printf("  %s: %zu tiles over %zu cells, worst %.2f/255\n",
                stops == 1 ? "flat" : "gradients", tiles.size(), covered, 255 * worst);
    // Flat tiles stop at 1 unit, where the field may still change by more than the tolerance.
    EXPECT_LE(worst, stops == 1 ? 3.0 / 255 : 2.0 / 255 + 1e-9);
    for (const drivers::GradientTile& t : tiles) {
      EXPECT_EQ(t.x1 - t.x0, t.y1 - t.y0) << "tiles are squares";
      EXPECT_EQ(t.x0, std::floor(t.x0)) << "on the whole-unit grid";
    }
  }
}

// Fast cells (the pdf driver paints them flat over its function shadings): every cell wholly
// inside the shape across which the field changes by more than the range, and no other, each in
// the cell's mean colour. Partly covered cells are left to the shading, whose fill anti-aliases
// the outline once.
TEST(VectorFieldTiles, FastCellsAreTheWhollyCoveredCellsWhereTheFieldChangesFast) {
  drivers::TileMask mask;
  mask.x0 = 0, mask.y0 = 0, mask.w = 100, mask.h = 100;
  for (int j = 0; j < 100; ++j)
    for (int i = 0; i < 100; ++i)
      mask.coverage.push_back(std::clamp(44.5 - std::hypot(i + 0.5 - 50, j + 0.5 - 50), 0.0, 1.0));
  const double range = 6.0 / 255;
  const std::vector<drivers::GradientTile> cells = drivers::fast_cells(test_field, mask, range);
  std::vector<int> listed(100 * 100, 0);
  for (const drivers::GradientTile& t : cells) {
    ASSERT_EQ(t.x1 - t.x0, 1.0);
    ASSERT_EQ(t.y1 - t.y0, 1.0);
    ASSERT_EQ(t.x0, std::floor(t.x0));
    ASSERT_TRUE(t.x0 >= 0 && t.x0 < 100 && t.y0 >= 0 && t.y0 < 100);
    ++listed[size_t(t.y0) * 100 + size_t(t.x0)];
  }
  size_t fast = 0, partial_fast = 0;
  for (int j = 0; j < 100; ++j)
    for (int i = 0; i < 100; ++i) {
      // The cell's range, densely (33 x 33 points, edges included).
      double lo[3] = {1e9, 1e9, 1e9}, hi[3] = {-1e9, -1e9, -1e9};
      for (int b = 0; b <= 32; ++b)
        for (int a = 0; a <= 32; ++a) {
          const forest::Colour c = test_field(i + a / 32.0, j + b / 32.0);
          const double v[3] = {c.r, c.g, c.b};
          for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], v[k]), hi[k] = std::max(hi[k], v[k]);
        }
      const double r = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
      const double cover = mask.coverage[size_t(j) * 100 + size_t(i)];
      const int n = listed[size_t(j) * 100 + size_t(i)];
      if (cover < 1) {
        EXPECT_EQ(n, 0) << "cell " << i << "," << j << " is not wholly covered";
        partial_fast += r > range;
        continue;
      }
      // The 7 x 7 grid the cells are found by sees a little less than the dense one.
      if (r > range * 1.02) {
        EXPECT_EQ(n, 1) << "cell " << i << "," << j << ": range " << 255 * r << "/255";
      }
      if (r <= range) {
        EXPECT_EQ(n, 0) << "cell " << i << "," << j << ": range " << 255 * r << "/255";
      }
      fast += n;
    }
  for (const drivers::GradientTile& t : cells) {
    const forest::Colour c = t.stops.front().colour;
    double m[3] = {0, 0, 0};
    for (int b = 0; b < 32; ++b)
      for (int a = 0; a < 32; ++a) {
        const forest::Colour f = test_field(t.x0 + (a + 0.5) / 32, t.y0 + (b + 0.5) / 32);
        m[0] += f.r / 1024, m[1] += f.g / 1024, m[2] += f.b / 1024;
      }
    EXPECT_LT(std::max({std::abs(c.r - m[0]), std::abs(c.g - m[1]), std::abs(c.b - m[2])}), 0.5 / 255)
        << "cell " << t.x0 << "," << t.y0 << " is not painted in its mean";
  }
  std::printf("  %zu fast cells wholly covered, %zu fast cells on the outline left to the shading\n", fast,
              partial_fast);
  EXPECT_GT(fast, 100u);
}

}  // namespace
}  // namespace catoptric::test
