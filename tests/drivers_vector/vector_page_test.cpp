// Page placement for the vector drivers (drivers/pdf/vector_page.hpp), against hand-computed
// page sizes and placements.
#include <gtest/gtest.h>

#include "pdf/vector_page.hpp"
#include "util/error.hpp"

namespace catoptric::test {
namespace {

forest::Forest four_by_three() {
  forest::Forest f;
  f.image_width = 640, f.image_height = 480;
  f.camera.half_width = 1, f.camera.half_height = 0.75;
  return f;
}

TEST(VectorPage, NamedAndExplicitPages) {
  double w = 0, h = 0;
  drivers::page_size_mm("A4", w, h);
  EXPECT_DOUBLE_EQ(w, 210);
  EXPECT_DOUBLE_EQ(h, 297);
  drivers::page_size_mm("a4-landscape", w, h);
  EXPECT_DOUBLE_EQ(w, 297);
  EXPECT_DOUBLE_EQ(h, 210);
  drivers::page_size_mm("8.5x11in", w, h);
  EXPECT_DOUBLE_EQ(w, 215.9);
  EXPECT_DOUBLE_EQ(h, 279.4);
  drivers::page_size_mm("100x50mm", w, h);
  EXPECT_DOUBLE_EQ(w, 100);
  EXPECT_DOUBLE_EQ(h, 50);
  EXPECT_THROW(drivers::page_size_mm("b7", w, h), InputError);
  EXPECT_THROW(drivers::page_size_mm("10x10furlong", w, h), InputError);
  EXPECT_THROW(drivers::page_size_mm("-1x10mm", w, h), InputError);
}

TEST(VectorPage, SizeInPixelsIsThePage) {
  drivers::DriverOptions o;
  o.width_px = 320, o.height_px = 240;
  const drivers::VectorPage p = drivers::vector_page(four_by_three(), o, {72, true, "", 72});
  EXPECT_DOUBLE_EQ(p.page_w, 320);
  EXPECT_DOUBLE_EQ(p.page_h, 240);
  EXPECT_DOUBLE_EQ(p.scale, 160);  // 240 pt / (2 * 0.75)
  const forest::Point tl = p.map({-1, 0.75});
  EXPECT_NEAR(tl.x, 0, 1e-12);
  EXPECT_NEAR(tl.y, 0, 1e-12);  // y down: the top edge is row 0
}

TEST(VectorPage, FitsCentredOnA4LandscapeWithMargin) {
  drivers::DriverOptions o;
  o.page = "a4-landscape";
  o.margin_mm = 10;
  // Plotter units: 297 x 210 mm = 11880 x 8400; room 11080 x 7600; 4:3 fits the height.
  const drivers::VectorPage p = drivers::vector_page(four_by_three(), o, {1016, false, "", 96});
  EXPECT_NEAR(p.page_w, 11880, 1e-9);
  EXPECT_NEAR(p.page_h, 8400, 1e-9);
  EXPECT_NEAR(p.pic_y1 - p.pic_y0, 7600, 1e-9);
  EXPECT_NEAR(p.pic_x1 - p.pic_x0, 7600 * 4.0 / 3, 1e-9);
  EXPECT_NEAR(p.pic_y0, 400, 1e-9);
  const forest::Point c = p.map({0, 0});
  EXPECT_NEAR(c.x, 5940, 1e-9);
  EXPECT_NEAR(c.y, 4200, 1e-9);
  o.margin_mm = 200;
  EXPECT_THROW(drivers::vector_page(four_by_three(), o, {1016, false, "", 96}), InputError);
}

}  // namespace
}  // namespace catoptric::test
