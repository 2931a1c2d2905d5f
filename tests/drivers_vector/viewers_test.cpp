// What the viewers show (issue 13): every sample and a few random scenes, drawn by each vector
// driver and rendered by the viewers people use (viewer_support.hpp), against the png driver's
// exact-coverage picture at the same size.
//
// Seams: the share of pixels more than 16/255 off, against the same viewer's share for the same
// scene at depth 0 (its own anti-aliasing floor: no reflections, so nothing to conflate), at
// 512 and 2048 px wide: at most 0.1 % above it. Colour: phong fields meet the bar (mean <= 1/255,
// 99 % of pixels within 4/255). Each comparison prints a row "viewer-table: | ... |", which
// tests/drivers_vector/viewer_table.sh collects into docs/drivers.md's table.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "drivers_vector/viewer_support.hpp"
#include "forest/file/forest_file.hpp"
#include "import/scene_or_structure.hpp"
#include "methods/ctm/ctm_build.hpp"
#include "methods/ctm/forest_convert.hpp"
#include "raster/png_read.hpp"
#include "scene/random_scene.hpp"
#include "test_support.hpp"

namespace catoptric::test {
namespace {

constexpr double kSeamExcess = 0.001;  // the 0.1 % above the viewer's floor

// Where a viewer, not the drawing, keeps a case from the bounds; each measured and explained
// in docs/drivers.md ("What the viewers show"). Seams: the reflections add high-contrast edges
// the depth-0 floor does not have, and poppler resolves coverage in 16 levels (1/8 off at worst,
// 28/255 on a 229/255 edge); the per-cell drawing this replaced was 0.6-1.1 % above the floor.
// (Chromium, which flattens a cubic only to about 1/8 px, gets lines within 1/16 px instead:
// DriverOptions::svg_flatness.) Colour (random-13, phong, brightly lit limbs that change by more
// than 4/255 within a pixel): poppler samples a function shading at the pixel's corner, not its
// centre, and MuPDF on a 32 x 32 grid over the shape's box (--pdf-fast-cells paints those pixels
// flat over the shading: "pdf-fast" below); Ghostscript does not anti-alias the clip a shading or
// a tile is painted through.
struct Limit {
  const char* scene;
  const char* driver;  // "" for all
  const char* viewer;
  int width;
  double excess;   // seam bound, instead of kSeamExcess
  double within4;  // colour: share within 4/255, instead of 0.99
};
constexpr Limit kViewerLimits[] = {
    {"thesis-order-failure", "", "poppler", 512, 0.0015, 0.99},
    // The molecule at its full depth (3; until 2026-12-25 these rows took depth 1, +0.095 %):
    // +0.117 % in poppler at 512, both PDF drivers; MuPDF +0.067 %, rsvg-convert +0.070 %,
    // Chromium +0.067 % on the same drawing. Its level-2 and level-3 reflections add
    // high-contrast edges that depth 0 does not have, and poppler paints a partly covered pixel
    // with (coverage in 16 levels) to the power 1.5 (Splash's splashAAGamma).
    {"molecule", "", "poppler", 512, 0.0013, 0.99},
    // random-13 (phong) misses issue 13's colour bar in the PDF viewers: Cairo's PDF in poppler
    // 98.07 % and MuPDF 98.77 % of pixels within 4/255, on the bright limbs of its large spheres
    // (above), and poppler +0.13 % over the seam floor; both PDF drivers in Ghostscript (98.3-98.6
    // %), which paints a shading through its clip without anti-aliasing and fills every pixel an
    // edge touches. With --pdf-fast-cells ("pdf-fast") poppler has 99.43 % and MuPDF 99.62 %,
    // within both bars; Ghostscript 98.64 % (docs/drivers.md, "What the viewers show"). Issue 13
    // is not resolved on it; these limits keep it from getting worse.
    {"random-13", "pdf", "", 512, 0.0040, 0.98},
    {"random-13", "", "Ghostscript", 512, kSeamExcess, 0.98},
};

Limit limit(const std::string& scene, const std::string& driver, Viewer v, int width) {
  for (const Limit& l : kViewerLimits)
    if (scene == l.scene && (!*l.driver || driver == l.driver) &&
        (!*l.viewer || std::string(viewer_name(v)) == l.viewer) && width == l.width)
      return l;
  return {"", "", "", width, kSeamExcess, 0.99};
}

struct Forests {
  std::string full, flat;     // the scene's forest and its depth-0 forest
  int width = 0, height = 0;  // the scene's raster (aspect)
};

// `driver` is a driver's name, or "pdf-fast": the pdf driver with --pdf-fast-cells.
void draw(const std::string& cpf, const std::string& driver, const std::string& out, int w, int h) {
  const std::string name = driver == "pdf-fast" ? "pdf --pdf-fast-cells" : driver;
  const RunResult r = run_cli("draw '" + cpf + "' -o '" + out + "' --driver " + name +
                              " --size " + std::to_string(w) + "x" + std::to_string(h));
  ASSERT_EQ(r.exit_code, 0) << r.err;
}

// Draws both forests with every vector driver and checks every viewer's picture.
void check_viewers(const std::string& scene, const Forests& f, int width, bool phong,
                   const std::string& dir) {
  const int height = int(std::lround(double(width) * f.height / f.width));
  const std::string base = dir + "/" + std::to_string(width);
  // Phong forests also through the pdf driver's fast cells.
  std::vector<std::string> drivers{"pdf", "pdf-haru", "svg"};
  if (phong) drivers.push_back("pdf-fast");
  Image reference[2];
  for (int k = 0; k < 2; ++k) {
    const std::string& cpf = k == 0 ? f.full : f.flat;
    const std::string stem = base + (k == 0 ? "-full" : "-flat");
    draw(cpf, "png", stem + ".png", width, height);
    reference[k] = read_png(stem + ".png");
    for (const std::string& d : drivers)
      draw(cpf, d, stem + "-" + d + (d == "svg" ? ".svg" : ".pdf"), width, height);
  }
  for (const std::string& driver : drivers) {
    const bool svg = driver == "svg";
    for (Viewer v : svg ? std::vector<Viewer>(std::begin(kSvgViewers), std::end(kSvgViewers))
                        : std::vector<Viewer>(std::begin(kPdfViewers), std::end(kPdfViewers))) {
      if (!viewer_missing(v).empty()) {
        const char* ci = std::getenv("CI");
        if (ci && std::string(ci) == "true") ADD_FAILURE() << viewer_missing(v) << " (CI=true)";
        std::printf("viewer-table: skipped %s: %s\n", viewer_name(v), viewer_missing(v).c_str());
        continue;
      }
      ViewDiff d[2];
      for (int k = 0; k < 2; ++k) {
        const std::string file =
            base + (k == 0 ? "-full-" : "-flat-") + driver + (svg ? ".svg" : ".pdf");
        d[k] = view_diff(reference[k], view(v, file, width, height, dir));
      }
      const double excess = d[0].over16 - d[1].over16;
      const Limit lim = limit(scene, driver, v, width);
      std::printf(
          "viewer-table: | %s | %d | %s | %s | %.3f %% | %.3f %% | %+.3f %% | %.2f/255 | %.2f %% "
          "|\n",
          scene.c_str(), width, driver.c_str(), viewer_name(v), 100 * d[0].over16, 100 * d[1].over16,
          100 * excess, 255 * d[0].mean, 100 * d[0].within4);
      // Ghostscript is not held to the seam bound: it paints every pixel an edge touches (its
      // "fill adjust"), so more edges mean more pixels off whatever the order.
      if (v != Viewer::kGhostscript) {
        EXPECT_LE(excess, lim.excess)
            << scene << " at " << width << " px, " << driver << " in " << viewer_name(v);
      }
      if (phong) {
        EXPECT_LE(d[0].mean, 1.0 / 255)
            << scene << " at " << width << " px, " << driver << " in " << viewer_name(v);
        EXPECT_GE(d[0].within4, lim.within4)
            << scene << " at " << width << " px, " << driver << " in " << viewer_name(v);
      }
    }
  }
}

// One sample: its forest and its depth-0 forest, both widths.
void check_sample(const std::string& scene) {
  const std::string dir = temp_dir(), json = source_path("samples/" + scene + ".json");
  Forests f{dir + "/full.cpf", dir + "/flat.cpf"};
  const std::string depth = "";
  for (const auto& [cpf, extra] :
       {std::pair{f.full, depth}, std::pair{f.flat, std::string(" --depth 0")}}) {
    const RunResult r = run_cli("build '" + json + "' -o '" + cpf + "' -q" + extra);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const forest::Forest header =
      forest::ForestFileReader(forest::file_bytes(f.full), f.full).header();
  f.width = int(header.image_width), f.height = int(header.image_height);
  for (int width : {512, 2048}) check_viewers(scene, f, width, header.shading.has_value(), dir);
  run_shell("rm -rf '" + dir + "'");  // tens of MB of pictures
}

TEST(VectorViewers, FiveBalls) {
  check_sample("five-balls");
}
TEST(VectorViewers, Kaleidoscope) {
  check_sample("kaleidoscope");
}
TEST(VectorViewers, Molecule) {
  check_sample("molecule");
}
TEST(VectorViewers, Orthographic) {
  check_sample("orthographic");
}
TEST(VectorViewers, PhongPair) {
  check_sample("phong-pair");
}
TEST(VectorViewers, ThesisOrderFailure) {
  check_sample("thesis-order-failure");
}
TEST(VectorViewers, TwoSpheres) {
  check_sample("two-spheres");
}

// Random scenes (src/scene/random_scene.hpp), flat and phong, at 512 px.
TEST(VectorViewers, RandomScenes) {
  for (uint64_t seed : {11u, 12u, 13u}) {
    RandomSceneOptions o;
    o.spheres = 6, o.max_depth = 2, o.width = 512, o.height = 384;  // drawn at its own size
    Scene s = random_scene(seed, o);
    const bool phong = seed == 13;
    if (phong) {
      s.shading = Shading::kPhong;
      s.lights = {{normalize(Vec3{1, 2, 3}), {0.9, 0.9, 0.85}}};
      for (Sphere& sp : s.spheres) sp.specular = 0.5, sp.shininess = 30;
    }
    const std::string dir = temp_dir(), name = "random-" + std::to_string(seed);
    Forests f{dir + "/full.cpf", dir + "/flat.cpf", s.width, s.height};
    CtmOptions c;
    forest::write_forest_file(ctm_to_forest(s, ctm_build(s, c)), f.full);
    c.max_depth = 0;
    forest::write_forest_file(ctm_to_forest(s, ctm_build(s, c)), f.flat);
    check_viewers(name, f, 512, phong, dir);
    run_shell("rm -rf '" + dir + "'");
  }
}

// 3AL1 at depth 0 (483 atoms 5 to 8 px across), drawn by the png driver and the pdf driver at
// 400 x 255, in `dir`: 3al1.png and 3al1.pdf.
constexpr int k3al1Width = 400, k3al1Height = 255;
void draw_3al1_at_depth_0(const std::string& dir) {
  Scene s = import::load_scene_or_structure(source_path("samples/3al1.pdb")).scene;
  CtmOptions c;
  c.max_depth = 0;
  const std::string cpf = dir + "/3al1.cpf";
  forest::write_forest_file(ctm_to_forest(s, ctm_build(s, c)), cpf);
  draw(cpf, "png", dir + "/3al1.png", k3al1Width, k3al1Height);
  draw(cpf, "pdf", dir + "/3al1.pdf", k3al1Width, k3al1Height);
}

// 3AL1 at depth 0 through the pdf driver, in poppler and MuPDF: its atoms keep every edge
// pixel. Each atom is a function shading, which these viewers paint only on the pixels its
// /Domain covers whole; with the domain the atom's box grown by a thousandth of it, each atom
// lost the partly covered rows and columns at its top, bottom and sides: 93 pixels more than
// 150/255 off the png driver in poppler (the largest 198/255), 38 in MuPDF. Grown by two device
// units (drivers/pdf/driver_pdf.cpp, field_fill), the largest is 120/255 and 123/255: what
// their anti-aliasing can do on an edge of a white atom against the dark background (poppler:
// 4 sub-rows and a coverage gamma of 1.5, docs/drivers.md), far below a lost pixel. Since the
// patches' polygons share their vertices (methods/ctm/loop_weld.hpp) the largest in poppler is
// 152/255 (110/255 before), at the left edge of a red atom beside a white one's sliver thinner
// than a pixel: the sliver now shares its boundary with the red atom and reaches under it by a
// lip, which shows beneath the red atom's anti-aliased edge. Hence 170, still below a lost
// pixel's 198.
TEST(VectorViewers, SmallPhongAtomsKeepTheirEdgePixels) {
  const std::string dir = temp_dir();
  draw_3al1_at_depth_0(dir);
  const Image exact = read_png(dir + "/3al1.png");
  for (Viewer v : {Viewer::kPoppler, Viewer::kMupdf}) {
    require_viewer(v);
    const ViewDiff d = view_diff(exact, view(v, dir + "/3al1.pdf", k3al1Width, k3al1Height, dir));
    EXPECT_LT(255 * d.worst, 170.0)
        << viewer_name(v) << ": a pixel " << 255 * d.worst << "/255 off the png driver";
  }
}

// 3AL1 at depth 0 through the pdf driver, in Ghostscript. Its PostScript functions carry
// numbers as long as the eye's distance squared (2435.820023479206): Ghostscript 10 drops a
// shading whose function has a number of 17 characters or more, with only "error in pattern",
// and drew 50 of the 483 balls (mean 14.9/255 off the png driver at 800 x 510; 3.0/255 with
// the numbers cut to 15 characters, drivers/pdf/ps_stack.hpp). The bound is far from both:
// what it catches is balls missing, not the viewer's sampling of the fields.
TEST(VectorViewers, GhostscriptDrawsEveryBallOfAMolecule) {
  require_viewer(Viewer::kGhostscript);
  const std::string dir = temp_dir();
  draw_3al1_at_depth_0(dir);
  const ViewDiff d = view_diff(read_png(dir + "/3al1.png"),
                               view(Viewer::kGhostscript, dir + "/3al1.pdf", k3al1Width, k3al1Height, dir));
  EXPECT_LT(255 * d.mean, 6.0) << "Ghostscript's picture is " << 255 * d.mean << "/255 off on average";
}

// 3AL1 (a bundled sample; most of its reflections at depth 1 are limb estimates) built for
// 512 x 326 and drawn at that size, as `render samples/3al1.pdb -o F` does at the scene's own
// size: in every viewer and every vector driver, the share of pixels more than 16/255 off the
// png driver is at most 0.1 % above the same viewer's at depth 0. Until 2026-12-25 the svg and
// pdf-haru drivers painted each estimate over its mirror's shape, whose outline edge then
// showed under the estimate's own, and the svg gradient's mean over its pixel missed the
// measured mean where the field bends within it (a highlight): rsvg-convert was +0.34 %,
// Chromium +0.30 %, pdf-haru in MuPDF +0.11 % over their floors. Now they are opaque shapes of
// their own at the measured mean (docs/drivers.md, "Limb estimates in vector files"): -0.21 %,
// -0.27 %, -0.18 %. The sample is not in the viewer table's rows, whose colour bar its small
// phong atoms miss in every viewer, at depth 0 too (the viewers' anti-aliasing on outlines of
// atoms 5 to 12 px across: rsvg-convert 93 % within 4/255).
// 3AL1 built for build_w x build_h and drawn at w x h, full and at depth 0: for each (viewer,
// file) pair, the share of pixels more than 16/255 off the png driver at most kSeamExcess above
// the same viewer's at depth 0.
void expect_protein_seams_within_bound(int build_w, int build_h, int w, int h,
                                       const std::vector<std::pair<Viewer, const char*>>& files) {
  const std::string dir = temp_dir(), pdb = source_path("samples/3al1.pdb");
  Image reference[2];
  for (int k = 0; k < 2; ++k) {
    const std::string stem = dir + (k == 0 ? "/full" : "/flat");
    const RunResult r = run_cli("build '" + pdb + "' --size " + std::to_string(build_w) + "x" +
                                std::to_string(build_h) + " -q -o '" + stem + ".cpf'" +
                                (k == 0 ? "" : " --depth 0"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    draw(stem + ".cpf", "png", stem + ".png", w, h);
    std::set<std::string> drawn;
    for (const auto& [v, ext] : files)
      if (drawn.insert(ext).second)
        draw(stem + ".cpf", ext == std::string("-haru.pdf") ? "pdf-haru" : ext + 1, stem + ext, w,
             h);
    reference[k] = read_png(stem + ".png");
  }
  for (const auto& [v, ext] : files) {
    require_viewer(v);
    const ViewDiff full = view_diff(reference[0], view(v, dir + "/full" + ext, w, h, dir)),
                   flat = view_diff(reference[1], view(v, dir + "/flat" + ext, w, h, dir));
    std::printf("  %s (%s): %.3f %% of pixels more than 16/255 off, %.3f %% at depth 0: %+.3f %%\n",
                viewer_name(v), ext, 100 * full.over16, 100 * flat.over16,
                100 * (full.over16 - flat.over16));
    EXPECT_LE(full.over16 - flat.over16, kSeamExcess) << viewer_name(v) << " " << ext;
  }
  run_shell("rm -rf '" + dir + "'");
}

TEST(VectorViewers, AProteinDrawnAtItsBuildSizeHasNoSeams) {
  expect_protein_seams_within_bound(512, 326, 512, 326,
                                    {{Viewer::kPoppler, ".pdf"},
                                     {Viewer::kMupdf, ".pdf"},
                                     {Viewer::kPoppler, "-haru.pdf"},
                                     {Viewer::kMupdf, "-haru.pdf"},
                                     {Viewer::kRsvg, ".svg"},
                                     {Viewer::kChromium, ".svg"}});
}

// The same built for 400 x 255 and drawn 2.56 times larger, at 1024 x 653, in the PDF drivers.
// There each estimate's piece spans several device pixels and shows its mirror's shading
// through its blend; the png driver, the reference, painted it in its one colour until
// 2026-12-25 and put the files +0.45 % and +0.56 % (pdf), +0.64 % and +0.82 % (pdf-haru) over
// poppler's and MuPDF's floors. It now blends them too (BandRaster::blend_estimates): -0.13 %,
// -0.00 %, -0.06 %, +0.09 %. The svg's estimates, opaque gradients, were painted over their
// mirror after it, so at the mirror's outline their anti-aliased edge lay over the mirror's and
// the page showed through both: rsvg-convert +0.29 %, Chromium +0.26 %. Since 2026-12-25 they are
// painted inside the mirror's masked group, whose mask cuts them at the outline once:
// +0.04 %, +0.03 % (docs/drivers.md, "Limb estimates in vector files").
TEST(VectorViewers, AProteinDrawnLargerThanItsBuildHasNoSeams) {
  expect_protein_seams_within_bound(400, 255, 1024, 653,
                                    {{Viewer::kPoppler, ".pdf"},
                                     {Viewer::kMupdf, ".pdf"},
                                     {Viewer::kPoppler, "-haru.pdf"},
                                     {Viewer::kMupdf, "-haru.pdf"},
                                     {Viewer::kRsvg, ".svg"},
                                     {Viewer::kChromium, ".svg"}});
}

// Within a k x k block of device pixels that one build pixel covers, the picture's variation
// about the block's mean against the reference's: mean |(a - mean a) - (r - mean r)| over the
// blocks where `a` and `b` differ at every pixel (the estimates' pieces), and the same for `b`.
struct BlockResiduals {
  size_t blocks = 0;
  double a = 0, b = 0;
};
BlockResiduals block_residuals(const Image& a, const Image& b, const Image& r, int k) {
  BlockResiduals out;
  const int w = a.width;
  for (int by = 0; by + k <= a.height; by += k)
    for (int bx = 0; bx + k <= w; bx += k) {
      bool differ = true;
      for (int j = 0; j < k && differ; ++j)
        for (int i = 0; i < k && differ; ++i) {
          const size_t p = 3 * (size_t(by + j) * w + bx + i);
          differ = std::abs(a.rgb[p] - b.rgb[p]) + std::abs(a.rgb[p + 1] - b.rgb[p + 1]) +
                       std::abs(a.rgb[p + 2] - b.rgb[p + 2]) > 0.5 / 255;
        }
      if (!differ) continue;
      ++out.blocks;
      for (int c = 0; c < 3; ++c) {
        double ma = 0, mb = 0, mr = 0;
        for (int j = 0; j < k; ++j)
          for (int i = 0; i < k; ++i) {
            const size_t p = 3 * (size_t(by + j) * w + bx + i) + c;
            ma += a.rgb[p], mb += b.rgb[p], mr += r.rgb[p];
          }
        ma /= k * k, mb /= k * k, mr /= k * k;
        for (int j = 0; j < k; ++j)
          for (int i = 0; i < k; ++i) {
            const size_t p = 3 * (size_t(by + j) * w + bx + i) + c;
            out.a += std::abs((a.rgb[p] - ma) - (r.rgb[p] - mr));
            out.b += std::abs((b.rgb[p] - mb) - (r.rgb[p] - mr));
          }
      }
    }
  const double n = double(std::max<size_t>(out.blocks, 1)) * k * k * 3;
  out.a /= n, out.b /= n;
  return out;
}

// 3AL1 built at 400 x 255 and its PDFs (pdf, pdf-haru) and SVG drawn at 1600 x 1020 (a page
// zoomed 4 x, or printed at 288 dpi), in poppler, MuPDF and Chromium, against `rt --spp 4` at
// 1600 x 1020 (rsvg-convert takes a minute on it and is left out). With the estimates blended,
// the shading goes on through their pieces: inside the pieces the picture's variation is closer
// to the ray tracer's than the flat squares' (which have none): measured 2026-12-25, pdf 5.4/255
// against 10.6/255 in poppler and 5.2 against 10.5 in MuPDF, pdf-haru 4.9 against 10.9 and 10.7,
// svg 5.8 against 10.4 in Chromium (docs/drivers.md, "Limb estimates in vector files"). And less
// of the whole picture is far off (more than 16/255: pdf 1.52 % against 2.33 % and 1.29 % against
// 2.17 %, pdf-haru 0.87 % against 2.06 % and 0.70 % against 1.81 %, svg 0.85 % against 1.86 %).
TEST(VectorViewers, LimbEstimatesKeepTheirMirrorsShadingWhenZoomed) {
  const std::string dir = temp_dir(), pdb = source_path("samples/3al1.pdb");
  RunResult r = run_cli("build '" + pdb + "' --size 400x255 -q -o '" + dir + "/f.cpf'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_cli("render '" + pdb + "' --method rt --spp 4 --size 1600x1020 -q -o '" + dir + "/rt.png'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Image rt = read_png(dir + "/rt.png");
  for (const char* ext : {".pdf", "-haru.pdf", ".svg"})
    for (const char* flat : {"", " --flat-estimates"}) {
      r = run_cli("draw '" + dir + "/f.cpf' --size 1600x1020 -o '" + dir +
                  (*flat ? "/flat" : "/blend") + ext + "'" + flat +
                  (std::string(ext) == "-haru.pdf" ? " --driver pdf-haru" : ""));
      ASSERT_EQ(r.exit_code, 0) << r.err;
    }
  for (const auto& [v, ext] :
       {std::pair{Viewer::kPoppler, ".pdf"}, std::pair{Viewer::kMupdf, ".pdf"},
        std::pair{Viewer::kPoppler, "-haru.pdf"}, std::pair{Viewer::kMupdf, "-haru.pdf"},
        std::pair{Viewer::kChromium, ".svg"}}) {
    require_viewer(v);
    const Image blend = view(v, dir + "/blend" + ext, 1600, 1020, dir),
                flat = view(v, dir + "/flat" + ext, 1600, 1020, dir);
    const BlockResiduals res = block_residuals(blend, flat, rt, 4);
    const ViewDiff db = view_diff(rt, blend), df = view_diff(rt, flat);
    std::printf(
        "  %s (%s): %zu estimate blocks; variation within them off the ray tracer's by %.2f/255 "
        "blended, %.2f/255 flat; whole picture > 16/255 off: %.3f %% blended, %.3f %% flat\n",
        viewer_name(v), ext, res.blocks, 255 * res.a, 255 * res.b, 100 * db.over16,
        100 * df.over16);
    EXPECT_GT(res.blocks, 2000u) << viewer_name(v) << " " << ext;
    EXPECT_LT(res.a, 0.8 * res.b) << viewer_name(v) << " " << ext;
    EXPECT_LE(db.over16, df.over16) << viewer_name(v) << " " << ext;
  }
  run_shell("rm -rf '" + dir + "'");
}

}  // namespace
}  // namespace catoptric::test
