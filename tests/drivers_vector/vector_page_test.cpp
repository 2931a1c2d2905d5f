// Page placement for the vector drivers (drivers/common/vector_page.hpp, in device units on top of
// page_geometry.hpp), against hand-computed page sizes and placements.
#include <gtest/gtest.h>

#include "common/vector_page.hpp"
#include "core/error.hpp"

namespace catoptric::test {
namespace {

forest::Forest four_by_three() {
  forest::Forest f;
  f.image_width = 640, f.image_height = 480;
  f.camera.half_width = 1, f.camera.half_height = 0.75;
  return f;
}

TEST(VectorPage, SizeInPixelsIsThePage) {
  drivers::DriverOptions o;
  o.width_px = 320, o.height_px = 240;
  const drivers::VectorPage p = drivers::vector_page(four_by_three(), o, {72, true, "", 72});
  // Points for pixels by default (72 dpi); --dpi 144 halves the page.
  drivers::DriverOptions o2 = o;
  o2.dpi = 144;
  const drivers::VectorPage half = drivers::vector_page(four_by_three(), o2, {72, true, "", 72});
  EXPECT_DOUBLE_EQ(half.page_w, 160);
  EXPECT_DOUBLE_EQ(half.scale, 80);
  EXPECT_DOUBLE_EQ(p.page_w, 320);
  EXPECT_DOUBLE_EQ(p.page_h, 240);
  EXPECT_DOUBLE_EQ(p.scale, 160);  // 240 pt / (2 * 0.75)
  const forest::Point tl = p.map({-1, 0.75});
  EXPECT_NEAR(tl.x, 0, 1e-12);
  EXPECT_NEAR(tl.y, 0, 1e-12);  // y down: the top edge is row 0
}

TEST(VectorPage, FitsCentredOnA4LandscapeWithMargin) {
  drivers::DriverOptions o;
  o.page = "297x210mm";
  o.margin_mm = 10;
  // Plotter units: 297 x 210 mm = 11880 x 8400; room 11080 x 7600; 4:3 fits the height.
  const drivers::VectorPage p = drivers::vector_page(four_by_three(), o, {1016, false, "", 96});
  EXPECT_NEAR(p.page_w, 11880, 1e-9);
  EXPECT_NEAR(p.page_h, 8400, 1e-9);
  EXPECT_NEAR(p.pic_y1 - p.pic_y0, 7600, 1e-9);
  EXPECT_NEAR(p.pic_x1 - p.pic_x0, 7600 * 4.0 / 3, 1e-9);
  EXPECT_NEAR(p.pic_y0, 400, 1e-9);  // y up: the bottom margin
  const forest::Point c = p.map({0, 0});
  EXPECT_NEAR(c.x, 5940, 1e-9);
  EXPECT_NEAR(c.y, 4200, 1e-9);
  const forest::Point low = p.map({0, -0.75});
  EXPECT_NEAR(low.y, 400, 1e-9);
  o.page = "a4";  // A4 portrait in PDF points, to 1/100 pt
  o.margin_mm = 0;
  const drivers::VectorPage a4 = drivers::vector_page(four_by_three(), o, {72, false, "", 72});
  EXPECT_NEAR(a4.page_w, 210 / 25.4 * 72, 0.005);
  EXPECT_NEAR(a4.page_h, 297 / 25.4 * 72, 0.005);
  o.page = "297x210mm";
  o.margin_mm = 200;
  EXPECT_THROW(drivers::vector_page(four_by_three(), o, {1016, false, "", 96}), InputError);
}

}  // namespace
}  // namespace catoptric::test
