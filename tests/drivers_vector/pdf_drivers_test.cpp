// Both PDF drivers on every fixture: qpdf --check accepts the file, pdftoppm rasterises it,
// and the raster is within 2/255 mean absolute difference of the PNG driver's picture (exact
// area coverage) at the same size. Cairo's phong fields must be native mesh shadings (no
// image), libharu's streams must all be compressed.
#include <gtest/gtest.h>

#include <cstdio>
#include <regex>

#include "drivers_vector/vector_test_support.hpp"
#include "fixtures/forest_fixtures.hpp"
#include "test_support.hpp"

namespace catoptric::test {
namespace {

std::string pdf_of(const std::string& driver, const Case& c, const std::string& dir,
                   drivers::DriverOptions o = {}) {
  o.width_px = c.width, o.height_px = c.height;
  const std::string path = dir + "/" + c.name + "." + driver + ".pdf";
  run_driver(driver, c.make(), o, path);
  return path;
}

void expect_qpdf_ok(const std::string& path) {
  const RunResult r = run_shell("qpdf --check '" + path + "'");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("No syntax or stream encoding errors"), std::string::npos) << r.out;
}

Image rasterise_pdf(const std::string& path, const Case& c) {
  const std::string stem = path + ".r";
  const RunResult r =
      run_shell("pdftoppm -png -singlefile -r 72 -scale-to-x " + std::to_string(c.width) +
                " -scale-to-y " + std::to_string(c.height) + " '" + path + "' '" + stem + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return read_image(stem + ".png");
}

void check_fills(const std::string& driver) {
  const std::string dir = temp_dir();
  for (const Case& c : kCases) {
    SCOPED_TRACE(std::string(driver) + " " + c.name);
    const std::string path = pdf_of(driver, c, dir);
    expect_qpdf_ok(path);
    const Image img = rasterise_pdf(path, c);
    ASSERT_EQ(img.width, c.width);
    ASSERT_EQ(img.height, c.height);
    const double mad =
        mean_abs_difference(img, reference_png(c.make(), c.width, c.height, path + ".ref.png"));
    EXPECT_LE(mad, 2.0 / 255) << "mean abs difference " << mad * 255 << "/255";
    std::printf("  %s %s: mean abs difference %.3f/255\n", driver.c_str(), c.name, mad * 255);
  }
}

// The QDF form: uncompressed streams, one object per block, so content is greppable.
std::string qdf_text(const std::string& path) {
  const RunResult r =
      run_shell("qpdf --qdf --object-streams=disable '" + path + "' '" + path + ".qdf'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return read_file(path + ".qdf");
}

TEST(VectorPdfCairo, FixturesPassQpdfAndMatchReference) {
  check_fills("pdf");
}

TEST(VectorPdfHaru, FixturesPassQpdfAndMatchReference) {
  check_fills("pdf-haru");
}

TEST(VectorPdfCairo, PhongIsNativeMeshShadingWithoutImages) {
  const std::string dir = temp_dir();
  const std::string text = qdf_text(pdf_of("pdf", kCases[1], dir));
  EXPECT_TRUE(std::regex_search(text, std::regex("/ShadingType [67]\\b"))) << "no mesh shading";
  EXPECT_EQ(text.find("/Image"), std::string::npos) << "an image XObject was embedded";
}

TEST(VectorPdfCairo, FlatFixtureHasNoShading) {
  const std::string dir = temp_dir();
  const std::string text = qdf_text(pdf_of("pdf", kCases[0], dir));
  EXPECT_EQ(text.find("/ShadingType"), std::string::npos);
  EXPECT_EQ(text.find("/Image"), std::string::npos);
  // Native curves: the content stream uses the cubic operator "c".
  EXPECT_TRUE(std::regex_search(text, std::regex("\\d c\\s"))) << "no cubic path operators";
}

TEST(VectorPdfHaru, EveryStreamIsCompressed) {
  const std::string dir = temp_dir();
  const std::string raw = read_file(pdf_of("pdf-haru", kCases[2], dir));
  size_t streams = 0, flate = 0;
  for (size_t at = 0; (at = raw.find("\nstream", at)) != std::string::npos; ++at) ++streams;
  for (size_t at = 0; (at = raw.find("/FlateDecode", at)) != std::string::npos; ++at) ++flate;
  EXPECT_GE(streams, 1u);
  EXPECT_EQ(flate, streams);
  // The uncompressed page would contain cubic operators in clear.
  EXPECT_FALSE(std::regex_search(raw, std::regex("\\d c\\s")));
}

// Outlines: white inside the picture except thin dark lines along the boundaries.
void check_outlines(const std::string& driver) {
  const std::string dir = temp_dir();
  drivers::DriverOptions o;
  o.outlines = true;
  const Case& c = kCases[0];
  const std::string path = pdf_of(driver, c, dir, o);
  expect_qpdf_ok(path);
  const Image img = rasterise_pdf(path, c);
  ASSERT_EQ(img.width, c.width);
  const std::vector<forest::Point> samples = boundary_samples(c.make(), c.width, c.height, 1.0);
  size_t missed = 0;
  for (const forest::Point& p : samples) {
    double darkest = 1;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = int(p.x) + dx, y = int(p.y) + dy;
        if (x >= 0 && y >= 0 && x < img.width && y < img.height)
          darkest = std::min(darkest, img.value(x, y, 0));
      }
    missed += darkest > 0.9;
  }
  EXPECT_EQ(missed, 0u) << "of " << samples.size() << " boundary samples";
  size_t dark = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) dark += img.value(x, y, 0) < 0.5;
  EXPECT_LT(double(dark), 0.1 * img.width * img.height) << "outlines look filled";
}

TEST(VectorPdfCairo, OutlinesFollowBoundaries) {
  check_outlines("pdf");
}
TEST(VectorPdfHaru, OutlinesFollowBoundaries) {
  check_outlines("pdf-haru");
}

TEST(VectorPdfCairo, PageSizeAndMargins) {
  const std::string dir = temp_dir();
  drivers::DriverOptions o;
  o.page = "a4";
  o.margin_mm = 10;
  const std::string path = dir + "/a4.pdf";
  run_driver("pdf", fixtures::fixture_discs(), o, path);
  const RunResult r = run_shell("pdfinfo '" + path + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // A4 is 210 x 297 mm = 595.276 x 841.89 pt; pdfinfo prints two decimals or fewer.
  EXPECT_TRUE(std::regex_search(r.out, std::regex("Page size:\\s+595\\.2\\d* x 841\\.89")))
      << r.out;
}

}  // namespace
}  // namespace catoptric::test
