// compare_images (src/raster/image_compare.hpp), the metric every accuracy bar is judged by,
// against differences computed by hand.
#include <gtest/gtest.h>

#include <stdexcept>

#include "raster/image_compare.hpp"

namespace catoptric {
namespace {

void set(Image& img, int i, double r, double g, double b) {
  double* p = img.at(i % img.width, i / img.width);
  p[0] = r, p[1] = g, p[2] = b;
}

TEST(ImageCompare, FourPixelsByHand) {
  Image a(2, 2), b(2, 2);
  set(a, 0, 0.5, 0.5, 0.5), set(b, 0, 0.5, 0.5, 0.5);                          // equal
  set(a, 1, 0.2, 0.4, 0.6), set(b, 1, 0.2 + 2 / 255.0, 0.4, 0.6 - 1 / 255.0);  // worst 2/255
  // Values are clamped to [0, 1] first: 1.5 against 1 and -0.2 against 0 are no difference.
  set(a, 2, 1.5, -0.2, 0.3), set(b, 2, 1.0, 0.0, 0.3 + 10 / 255.0);  // worst 10/255
  set(a, 3, 0, 0, 0), set(b, 3, 4 / 255.0, 4 / 255.0, 4 / 255.0);    // exactly 4/255: within
  const ImageDiff d = compare_images(a, b);
  EXPECT_EQ(d.pixels, 4);
  // Sum of absolute differences: 0 + 3/255 + 10/255 + 12/255, over 4 pixels x 3 channels.
  EXPECT_NEAR(d.mean_abs, 25.0 / 255 / 12, 1e-15);
  EXPECT_NEAR(d.max_abs, 10.0 / 255, 1e-15);
  EXPECT_DOUBLE_EQ(d.within_4, 0.75);
  EXPECT_FALSE(d.meets_bar());  // mean 2.08/255 > 1/255
  // Symmetric in its arguments.
  const ImageDiff e = compare_images(b, a);
  EXPECT_EQ(e.mean_abs, d.mean_abs);
  EXPECT_EQ(e.within_4, d.within_4);
}

TEST(ImageCompare, PercentileAndBarOnAHundredPixels) {
  // 99 pixels off by 1/255 in green, one off by 200/255 in blue: 99% of pixels are within
  // 1/255, the mean is (99 + 200) / 255 / 300, and one pixel of 100 is outside 4/255.
  Image a(10, 10), b(10, 10);
  for (int i = 0; i < 100; ++i) set(a, i, 0.1, 0.1, 0.1), set(b, i, 0.1, 0.1 + 1 / 255.0, 0.1);
  set(b, 57, 0.1, 0.1, 0.1 + 200 / 255.0);
  const ImageDiff d = compare_images(a, b);
  EXPECT_NEAR(d.p99, 1.0 / 255, 1e-12);
  EXPECT_NEAR(d.max_abs, 200.0 / 255, 1e-12);
  EXPECT_NEAR(d.mean_abs, 299.0 / 255 / 300, 1e-12);
  EXPECT_DOUBLE_EQ(d.within_4, 0.99);
  EXPECT_TRUE(d.meets_bar());  // mean 0.997/255, exactly 99% within 4/255
  // A second pixel outside 4/255 breaks the 99% bar; the mean still passes.
  set(b, 3, 0.1 + 5 / 255.0, 0.1, 0.1);
  const ImageDiff two = compare_images(a, b);
  EXPECT_DOUBLE_EQ(two.within_4, 0.98);
  EXPECT_FALSE(two.meets_bar());
  EXPECT_NEAR(two.p99, 5.0 / 255, 1e-12);
}

TEST(ImageCompare, IdenticalImagesAndSizeMismatch) {
  Image a(3, 2), b(3, 2);
  for (int i = 0; i < 6; ++i) set(a, i, 0.1 * i, 0.5, 1.0), set(b, i, 0.1 * i, 0.5, 1.0);
  const ImageDiff d = compare_images(a, b);
  EXPECT_EQ(d.mean_abs, 0.0);
  EXPECT_EQ(d.max_abs, 0.0);
  EXPECT_EQ(d.within_4, 1.0);
  EXPECT_TRUE(d.meets_bar());
  EXPECT_THROW(compare_images(a, Image(2, 3)), std::invalid_argument);
}

}  // namespace
}  // namespace catoptric
