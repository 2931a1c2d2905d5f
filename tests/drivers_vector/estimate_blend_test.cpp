// Limb estimates in vector files (forest/estimate_blend.hpp): painted over their
// mirror's shading with multiply and screen fills instead of flat. Checked three ways: the
// blend's arithmetic against the mean it must give; the painter's plan, composited with exact
// coverage, leaves nothing but the estimate's own mirror beneath an estimate. (What viewers show
// of them zoomed: VectorViewers.LimbEstimatesKeepTheirMirrorsShadingWhenZoomed.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <tuple>

#include "common/field_tiles.hpp"
#include "common/paint_plan.hpp"
#include "common/vector_page.hpp"
#include "drivers_vector/vector_test_support.hpp"
#include "forest/estimate_blend.hpp"
#include "import/scene_or_structure.hpp"
#include "methods/ctm/ctm_build.hpp"
#include "methods/ctm/forest_convert.hpp"
#include "svg/driver_svg.hpp"

namespace catoptric::test {
namespace {

using forest::channel;

// Any field beneath whose mean is mean - change comes out with mean `mean`, and keeps its
// ordering (the shading's variation, scaled): multiply and screen are linear in what lies beneath.
TEST(EstimateBlend, MapsTheFieldsMeanToTheEstimatesMean) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 2000; ++trial) {
    double field[3][16];
    forest::Colour mean, change;
    for (int c = 0; c < 3; ++c) {
      double sum = 0;
      const double base = u(rng), spread = u(rng) * std::min(base, 1 - base);
      for (double& v : field[c]) sum += v = base + spread * (2 * u(rng) - 1);
      const double beneath = sum / 16, target = trial % 7 == 0 ? beneath : u(rng);
      channel(mean, c) = target;
      channel(change, c) = target - beneath;
    }
    const forest::EstimateBlend b = forest::estimate_blend(mean, change);
    for (int c = 0; c < 3; ++c) {
      double sum = 0;
      for (int k = 0; k < 16; ++k) {
        const double v = forest::apply_estimate_blend(b, c, field[c][k]);
        EXPECT_GE(v, -1e-12);
        EXPECT_LE(v, 1 + 1e-12);
        sum += v;
        for (int j = 0; j < 16; ++j)
          if (field[c][j] < field[c][k]) {
            EXPECT_LE(forest::apply_estimate_blend(b, c, field[c][j]), v + 1e-12);
          }
      }
      EXPECT_NEAR(sum / 16, channel(mean, c), 1e-9) << "trial " << trial << " channel " << c;
    }
    if (trial % 7 == 0) {
      EXPECT_FALSE(b.multiply || b.screen);  // no change: no fill
    }
  }
}

// 3AL1 (491 phong atoms) at depth 1, built at a small size: most of its reflections are limb
// estimates.
forest::Forest small_protein_forest(int width, int height) {
  Scene s = import::load_scene_or_structure(source_path("samples/3al1.pdb")).scene;
  s.width = width, s.height = height;
  return ctm_to_forest(s, ctm_build(s, CtmOptions{}));
}

// The plan composited with exact coverage, keeping in each pixel the share of every node it
// shows: where an estimate covers a pixel whole, what lies beneath it just before it is painted
// is its mirror (no neighbour's lip reaches under it), so the blend acts on its mirror's field.
// Slivers of the page or a neighbour may show, where an estimate's piece runs a grid point
// outside its mirror's outline (PaintPlan::unmatched).
TEST(EstimateBlend, NothingButTheMirrorLiesBeneathAnEstimate) {
  const forest::Forest f = small_protein_forest(200, 128);
  const drivers::PaintPlan plan = drivers::paint_plan(f, true, drivers::EstimatePaint::kOverMirror);
  ASSERT_TRUE(plan.painter && plan.phong) << plan.why_per_cell;
  const int w = 800, h = 512;  // four device pixels to each of the build's
  const raster::DeviceMap map = detail::device_map(f, w, h);
  using Shares = std::vector<std::pair<uint32_t, double>>;  // (node, share of the pixel)
  std::vector<Shares> shown(size_t(w) * h);
  raster::BandRaster band(w, h);
  size_t estimates = 0, checked = 0, short_of = 0;
  double least = 1;  // the smallest share of the mirror beneath an estimate
  for (const drivers::PaintShape& s : plan.shapes) {
    band.begin(0, h);
    std::vector<forest::Loop> loops;
    for (const auto& l : s.loops) loops.push_back({l, {}});
    band.add_region(loops, map, {1, 1, 1});
    const std::vector<double>& cov = band.coverage();
    if (s.blend) {  // it leaves its mirror's field beneath, scaled: the shares stay
      ++estimates;
      const uint32_t mirror = uint32_t(f.nodes[s.node].parent);
      for (size_t p = 0; p < shown.size(); ++p) {
        if (cov[p] < 1 - 1e-9) continue;
        double share = 0;
        for (const auto& [node, a] : shown[p]) share += node == mirror ? a : 0;
        ++checked;
        short_of += share < 0.98;
        least = std::min(least, share);
      }
      continue;
    }
    EXPECT_FALSE(f.is_estimate(s.node)) << "an estimate painted flat";
    for (size_t p = 0; p < shown.size(); ++p) {
      const double a = std::min(1.0, cov[p]);
      if (a <= 0) continue;
      Shares& sh = shown[p];
      for (auto& e : sh) e.second *= 1 - a;
      std::erase_if(sh, [](const auto& e) { return e.second < 1e-6; });
      sh.emplace_back(s.node, a);
    }
  }
  std::printf(
      "  %zu estimates blended; %zu pixels wholly inside one: %zu with less than 98 %% of their "
      "mirror beneath (the least %.4f)\n",
      estimates, checked, short_of, least);
  EXPECT_GT(estimates, 500u);
  EXPECT_GT(checked, 5000u);
  // Measured: 12 of 20 190, the least 0.910 (the rest the page, through the sliver); 0 of 20 855,
  // the least 0.995, on 2026-12-25. With the
  // neighbours' lips reaching under the estimates, as under any other shape: 182 of 26 135, the
  // least 0.107.
  EXPECT_LE(double(short_of), 1e-3 * double(checked));
  EXPECT_GE(least, 0.9);
  // Flat estimates (--flat-estimates) are ordinary shapes of the plan, as before.
  for (const drivers::PaintShape& s :
       drivers::paint_plan(f, true, drivers::EstimatePaint::kFlat).shapes)
    EXPECT_FALSE(s.blend);
}

// EstimatePaint::kOpaque (the svg driver's): where the estimates' pieces are whole device
// pixels, they are shapes of their own with blend fills, laid out as flat ones (their mirror
// leaves them out, so its edge is not painted under theirs); elsewhere they are painted over
// their mirrors, as kOverMirror. Not knowing the device's pixel, the plan cannot tell.
TEST(EstimateBlend, OpaqueEstimatesAreShapesOfTheirOwnWhereTheyAreDevicePixels) {
  const forest::Forest f = small_protein_forest(200, 128);
  // Built for 200 x 128, the cell search's leaves are pixels of 400 x 256: the build takes at
  // least 256 rows (methods/ctm/ctm_build.hpp).
  auto pixel = [&](int w, int h) { return 1 / drawn_device_map(f, w, h).scale; };
  EXPECT_EQ(drivers::estimate_pixel_ratio(f, pixel(400, 256)), 1);
  EXPECT_EQ(drivers::estimate_pixel_ratio(f, pixel(800, 512)), 2);
  EXPECT_EQ(drivers::estimate_pixel_ratio(f, pixel(1600, 1024)), 4);
  EXPECT_EQ(drivers::estimate_pixel_ratio(f, pixel(600, 384)), 0);
  EXPECT_EQ(drivers::estimate_pixel_ratio(f, pixel(200, 128)), 0);
  EXPECT_EQ(drivers::estimate_pixel_ratio(f, 0), 0);
  for (const auto& [w, h, own] : {std::tuple{400, 256, true}, std::tuple{1600, 1024, true},
                                  std::tuple{600, 384, false}, std::tuple{0, 0, false}}) {
    const drivers::PaintPlan p =
        drivers::paint_plan(f, true, drivers::EstimatePaint::kOpaque, w ? pixel(w, h) : 0);
    const drivers::PaintPlan over =
        drivers::paint_plan(f, true, drivers::EstimatePaint::kOverMirror, w ? pixel(w, h) : 0);
    EXPECT_EQ(p.estimates_over_mirror, !own) << w << " x " << h;
    EXPECT_TRUE(over.estimates_over_mirror);
    size_t blended = 0, flat = 0;
    for (const drivers::PaintShape& s : p.shapes) blended += s.blend, flat += s.flat && !s.blend;
    EXPECT_GT(blended, 500u) << w << " x " << h;
    EXPECT_EQ(flat, 0u) << w << " x " << h;
    if (!own) continue;
    // Laid out as the flat plan: the same shapes, the same outlines.
    const drivers::PaintPlan flat_plan =
        drivers::paint_plan(f, true, drivers::EstimatePaint::kFlat, pixel(w, h));
    ASSERT_EQ(flat_plan.shapes.size(), p.shapes.size());
    for (size_t i = 0; i < p.shapes.size(); ++i) {
      EXPECT_EQ(p.shapes[i].node, flat_plan.shapes[i].node);
      EXPECT_EQ(p.shapes[i].loops.size(), flat_plan.shapes[i].loops.size());
    }
  }
}

// The svg driver, drawing estimates over their mirrors (a page that is not a whole number of
// build pixels), paints each one inside its mirror's masked group, so that the mask cuts it at
// the mirror's outline and that outline is anti-aliased once (docs/drivers.md, "Limb estimates
// in vector files"); where they are whole device pixels they stay shapes of their own, outside
// every mask, which leaves them out. Read from the file: each `<g id=M mask=...>` ... `</g>` and
// the estimates' paths (ids "M.M" for a mirror "M", node_name) inside and outside of them.
TEST(EstimateBlend, SvgPaintsEstimatesOverTheirMirrorsInsideTheMirrorsMask) {
  const forest::Forest f = small_protein_forest(200, 128);
  std::set<std::string> estimate_names;
  for (uint32_t n = 0; n < f.nodes.size(); ++n)
    if (f.is_estimate(n)) {
      std::set<std::string> fresh;  // the name as an id, sanitised but not yet taken
      estimate_names.insert(drivers::xml_id(f.node_name(n), fresh));
    }
  ASSERT_GT(estimate_names.size(), 300u);  // one name for all of a mirror's estimates
  for (const auto& [w, h, inside_expected] :
       {std::tuple{600, 384, true}, std::tuple{400, 256, false}}) {
    drivers::DriverOptions o;
    o.width_px = w, o.height_px = h;
    const std::string svg = temp_dir() + "/p.svg";
    run_driver("svg", f, o, svg);
    std::istringstream in(read_file(svg));
    std::string line, group;  // the masked group open, if any
    size_t inside = 0, outside = 0, elsewhere = 0;
    while (std::getline(in, line)) {
      if (line.rfind("<g id=\"", 0) == 0 && line.find(" mask=") != std::string::npos) {
        group = line.substr(7, line.find('"', 7) - 7);
        continue;
      }
      if (line == "</g>") group.clear();
      const size_t at = line.find("<path id=\"");  // (after its gradient, on one line)
      if (at == std::string::npos) continue;
      std::string id = line.substr(at + 10, line.find('"', at + 10) - at - 10);
      const size_t dash = id.rfind('-');  // xml_id's suffix for a repeated name
      if (!estimate_names.count(id) && dash != std::string::npos) id.erase(dash);
      if (!estimate_names.count(id)) continue;
      const std::string mirror = id.substr(0, id.size() / 2);  // "M.M" -> "M"
      if (group.empty())
        ++outside;
      else if (group == mirror || group.rfind(mirror + "-", 0) == 0)
        ++inside;
      else
        ++elsewhere;
    }
    EXPECT_EQ(elsewhere, 0u) << w << " x " << h;
    if (inside_expected) {
      EXPECT_GT(inside, 500u) << w << " x " << h;
      EXPECT_EQ(outside, 0u) << w << " x " << h;
    } else {
      EXPECT_EQ(inside, 0u) << w << " x " << h;
      EXPECT_GT(outside, 500u) << w << " x " << h;
    }
  }
}

// An opaque estimate's tiles (common/field_tiles.hpp, opaque_estimate_tiles): its mirror's field
// blended, shifted so that their mean over the piece, at each device unit's centre weighted by
// the piece's coverage, is the estimate's measured mean. As the svg driver makes them (one
// two-stop gradient) and as pdf-haru does (flat tiles within its piece tolerance), drawn at the
// build's size (each piece a device pixel) and 4 x larger.
TEST(EstimateBlend, OpaqueTilesHaveTheEstimatesMeanOverTheirPiece) {
  const forest::Forest f = small_protein_forest(200, 128);
  for (const auto& [w, h, y_down] : {std::tuple{400, 256, true}, std::tuple{1600, 1024, false}}) {
    drivers::DriverOptions o;
    o.width_px = w, o.height_px = h;
    const drivers::VectorPage page = drivers::vector_page(f, o, {72, y_down, "", 72});
    const drivers::PaintPlan plan =
        drivers::paint_plan(f, true, drivers::EstimatePaint::kOpaque, 1 / page.scale);
    drivers::TileOptions flat;
    flat.max_stops = 1, flat.tolerance = 2.0 / 255, flat.min_size = 1;
    size_t checked = 0, off = 0, clamped = 0;
    for (const drivers::PaintShape& s : plan.shapes) {
      if (!s.blend || checked >= 800) continue;
      for (const drivers::TileOptions* opt :
           std::vector<const drivers::TileOptions*>{nullptr, &flat}) {
        const std::vector<drivers::GradientTile> tiles =
            drivers::opaque_estimate_tiles(f, page, s, opt);
        const std::optional<forest::Colour> mean = drivers::tiles_mean_over_shape(tiles, page, s);
        if (!mean) continue;
        ++checked;
        bool at_bound = false;  // a stop clamped to [0, 1] cannot carry the whole shift
        for (const drivers::GradientTile& t : tiles)
          for (const drivers::GradientStop& st : t.stops)
            for (double v : {st.colour.r, st.colour.g, st.colour.b}) at_bound |= v <= 0 || v >= 1;
        clamped += at_bound;
        // The measured mean clamped, as a file's colour is (a highlight's may measure over 1).
        auto c01 = [](double v) { return std::clamp(v, 0.0, 1.0); };
        const double e =
            std::max({std::abs(mean->r - c01(s.colour.r)), std::abs(mean->g - c01(s.colour.g)),
                      std::abs(mean->b - c01(s.colour.b))});
        if (!at_bound) {
          EXPECT_LT(e, 1e-9) << w << " x " << h;
        }
        off += e > 1e-6;
      }
    }
    std::printf("  %d x %d: %zu tile sets, %zu with a stop at 0 or 1, %zu more than 1e-6 off\n", w,
                h, checked, clamped, off);
    EXPECT_GE(checked, 800u);
    EXPECT_EQ(off, 0u);
  }
}

}  // namespace
}  // namespace catoptric::test
