// Page geometry: sizes from --size / --page / --dpi / --margin, uniform centred mapping, and
// the scene spec's pixel grid when nothing is asked.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>

#include "fixtures/forest_fixtures.hpp"
#include "common/page_geometry.hpp"
#include "core/error.hpp"

namespace catoptric::drivers {
namespace {

const forest::Forest& header() {
  static const forest::Forest f = fixtures::fixture_discs();  // 640 x 480, w = 1, h = 0.75
  return f;
}

// The spec's pixel grid of a W x H raster over the fixture's image plane (w = 1, h = 0.75):
// pixel (i, j) is centred at x = (2 (i + 0.5) / W - 1) w, y = (1 - 2 (j + 0.5) / H) h, which the
// map must put at device (i + 0.5, j + 0.5). Checked at three columns and three rows.
void expect_spec_pixel_grid(const PageGeometry& g, std::initializer_list<int> cols, std::initializer_list<int> rows) {
  const double W = g.width_px, H = g.height_px, w = 1.0, h = 0.75;
  for (int i : cols)
    for (int j : rows) {
      const forest::Point p = g.map.apply({(2 * (i + 0.5) / W - 1) * w, (1 - 2 * (j + 0.5) / H) * h});
      EXPECT_NEAR(p.x, i + 0.5, 1e-9);
      EXPECT_NEAR(p.y, j + 0.5, 1e-9);
    }
}

TEST(PageGeometry, DefaultIsTheSpecPixelGrid) {
  const PageGeometry g = resolve_page(header(), DriverOptions{}, 96);
  EXPECT_EQ(g.width_px, 640);
  EXPECT_EQ(g.height_px, 480);
  expect_spec_pixel_grid(g, {0, 17, 639}, {0, 250, 479});
}

TEST(PageGeometry, SizeFitsAndCentresWithoutDistortion) {
  DriverOptions o;
  o.width_px = 1000, o.height_px = 1000;
  const PageGeometry g = resolve_page(header(), o, 96);
  EXPECT_DOUBLE_EQ(g.map.scale, 500);  // min(1000 / 2w, 1000 / 2h)
  EXPECT_DOUBLE_EQ(g.pic_x0, 0);
  EXPECT_DOUBLE_EQ(g.pic_x1, 1000);
  EXPECT_DOUBLE_EQ(g.pic_y0, 125);
  EXPECT_DOUBLE_EQ(g.pic_y1, 875);
  EXPECT_NEAR((g.pic_x1 - g.pic_x0) / (g.pic_y1 - g.pic_y0), 4.0 / 3.0, 1e-12);  // aspect kept
}

// A size the CLI accepts as keeping the aspect (within one pixel) but not exactly it: the
// device is filled as the spec's pixel grid fills it (what rt samples), not letterboxed by a
// fraction of a pixel. 640 x 480 shown at 511 x 384: letterboxed, the picture would be 511.0 x
// 383.25 px, leaving 0.375 px of background at the top and bottom.
TEST(PageGeometry, SizeOfNearlyTheAspectIsFilledAsTheSpecGridFillsIt) {
  DriverOptions o;
  o.width_px = 511, o.height_px = 384;
  const PageGeometry g = resolve_page(header(), o, 96);
  expect_spec_pixel_grid(g, {0, 200, 510}, {0, 100, 383});
  EXPECT_DOUBLE_EQ(g.pic_y0, 0);
  EXPECT_DOUBLE_EQ(g.pic_y1, 384);
  EXPECT_NEAR(g.map.y_stretch, (384 / 1.5) / (511 / 2.0), 1e-15);
  // Off by more than a pixel, or with a margin: uniform and centred, as before.
  o.width_px = 500, o.height_px = 384;
  EXPECT_EQ(resolve_page(header(), o, 96).map.y_stretch, 1.0);
  o.width_px = 511, o.margin_mm = 1;
  EXPECT_EQ(resolve_page(header(), o, 96).map.y_stretch, 1.0);
}

TEST(PageGeometry, NamedAndCustomPages) {
  DriverOptions o;
  o.dpi = 300;
  struct Case {
    const char* page;
    int w, h;
  } cases[] = {{"a4", 2480, 3508},        {"A4", 2480, 3508},     {"21x29.7cm", 2480, 3508},
               {"210x297mm", 2480, 3508}, {"letter", 2550, 3300}, {"8.5x11in", 2550, 3300},
               {"a3", 3508, 4961},        {"legal", 2550, 4200}};
  for (const Case& c : cases) {
    o.page = c.page;
    const PageGeometry g = resolve_page(header(), o, 96);
    EXPECT_EQ(g.width_px, c.w) << c.page;
    EXPECT_EQ(g.height_px, c.h) << c.page;
    EXPECT_DOUBLE_EQ(g.map.scale, g.width_px / 2.0) << c.page;  // portrait page: width limits
    EXPECT_DOUBLE_EQ(g.map.oy, g.height_px / 2.0);
  }
}

TEST(PageGeometry, MarginsAndNativeSize) {
  DriverOptions o;
  o.page = "a4", o.dpi = 100, o.margin_mm = 25.4;  // one inch = 100 px each side
  PageGeometry g = resolve_page(header(), o, 96);
  EXPECT_NEAR(g.pic_x0, 100, 1e-9);
  EXPECT_NEAR(g.pic_x1, g.width_px - 100, 1e-9);
  o.fit = false;
  o.margin_mm = 0;
  g = resolve_page(header(), o, 96);
  EXPECT_DOUBLE_EQ(g.map.scale, 320);  // the forest's raster: 480 px over 2h = 1.5
  EXPECT_NEAR(g.pic_x1 - g.pic_x0, 640, 1e-9);
  EXPECT_NEAR(g.pic_x0 + g.pic_x1, g.width_px, 1e-9);  // centred
}

TEST(PageGeometry, BadRequestsAreInputErrors) {
  auto bad = [](DriverOptions o) { EXPECT_THROW(resolve_page(header(), o, 96), InputError); };
  DriverOptions o;
  for (const char* p :
       {"a9", "10x10", "0x10mm", "x10mm", "10xmm", "abcmm", "-5x10in", "1e9x1e9in", "nanxnanmm"}) {
    o.page = p;
    bad(o);
  }
  o = {};
  o.page = "a4", o.margin_mm = 150;
  bad(o);
  o = {};
  o.page = "a4", o.width_px = 10, o.height_px = 10;
  bad(o);
  o = {};
  o.width_px = 1 << 21, o.height_px = 10;
  bad(o);
  o = {};
  o.dpi = -3;
  bad(o);
}

}  // namespace
}  // namespace catoptric::drivers
