// The SVG driver: xmllint accepts every fixture's file, rsvg-convert rasterises it within
// 2/255 mean absolute difference of the PNG driver's picture (exact area coverage), groups
// and ids follow the reflection tree, and phong fields become flat pieces (no bitmap).
#include <gtest/gtest.h>

#include <cstdio>
#include <regex>
#include <set>

#include "drivers_vector/vector_test_support.hpp"
#include "fixtures/forest_fixtures.hpp"
#include "svg/driver_svg.hpp"
#include "test_support.hpp"

namespace catoptric::test {
namespace {

std::string svg_of(const Case& c, const std::string& dir, drivers::DriverOptions o = {}) {
  o.width_px = c.width, o.height_px = c.height;
  const std::string path = dir + "/" + c.name + ".svg";
  run_driver("svg", c.make(), o, path);
  return path;
}

std::string xpath(const std::string& path, const std::string& expr) {
  const RunResult r = run_shell("xmllint --xpath \"" + expr + "\" '" + path + "'");
  std::string out = r.exit_code == 0 ? r.out : "";
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

TEST(VectorSvg, FixturesAreValidXmlAndMatchReference) {
  const std::string dir = temp_dir();
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.name);
    const std::string path = svg_of(c, dir);
    const RunResult lint = run_shell("xmllint --noout '" + path + "'");
    EXPECT_EQ(lint.exit_code, 0) << lint.err;
    const RunResult r =
        run_shell("rsvg-convert -w " + std::to_string(c.width) + " -h " + std::to_string(c.height) +
                  " -o '" + path + ".png' '" + path + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // rsvg writes RGBA; pngtopnm drops alpha (the picture is opaque: the background rect).
    const Image img = read_image(path + ".png");
    ASSERT_EQ(img.width, c.width);
    ASSERT_EQ(img.height, c.height);
    const double mad =
        mean_abs_difference(img, reference_png(c.make(), c.width, c.height, path + ".ref.png"));
    EXPECT_LE(mad, 2.0 / 255) << "mean abs difference " << mad * 255 << "/255";
    std::printf("  svg %s: mean abs difference %.3f/255\n", c.name, mad * 255);
    const std::string text = read_file(path);
    EXPECT_EQ(text.find("<image"), std::string::npos);
    EXPECT_EQ(text.find("Gradient"), std::string::npos);
  }
}

TEST(VectorSvg, OneGroupPerLevelAndIdsPerNode) {
  const std::string dir = temp_dir();
  const std::string path = svg_of(kCases[0], dir);
  const forest::Forest f = fixtures::fixture_discs();
  std::set<uint32_t> levels;
  for (const forest::Patch& p : f.subdivision) levels.insert(f.nodes[p.node].level);
  EXPECT_EQ(xpath(path, "count(//*[local-name()='g'][starts-with(@id,'level')])"),
            std::to_string(levels.size()));
  // Every subdivision patch is a path inside its level's group, named after its node.
  for (const forest::Patch& p : f.subdivision) {
    const std::string name = f.node_name(p.node);
    const std::string level = "level" + std::to_string(f.nodes[p.node].level);
    const std::string n =
        xpath(path, "count(//*[@id='" + level + "']/*[local-name()='path'][@id='" + name +
                        "' or starts-with(@id,'" + name + "-')])");
    EXPECT_NE(n, "0") << name << " in " << level;
    EXPECT_NE(n, "") << name;
  }
}

TEST(VectorSvg, IdsAreUniqueInDenseForest) {
  const std::string dir = temp_dir();
  const std::string text = read_file(svg_of(kCases[2], dir));
  std::set<std::string> ids;
  const std::regex id_re("id=\"([^\"]*)\"");
  size_t count = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), id_re);
       it != std::sregex_iterator(); ++it) {
    ids.insert((*it)[1]);
    ++count;
  }
  EXPECT_EQ(ids.size(), count) << "duplicate ids";
  EXPECT_GE(count, 64u);  // one per patch at least
}

TEST(VectorSvg, XmlIdSanitisesAndDeduplicates) {
  std::set<std::string> used;
  EXPECT_EQ(drivers::xml_id("BCA", used), "BCA");
  EXPECT_EQ(drivers::xml_id("BCA", used), "BCA-2");
  EXPECT_EQ(drivers::xml_id("BCA", used), "BCA-3");
  EXPECT_EQ(drivers::xml_id("12.Mol", used), "n12.Mol");
  EXPECT_EQ(drivers::xml_id("a b<c>&\"", used), "a_b_c___");
  EXPECT_EQ(drivers::xml_id("", used), "n");
  EXPECT_EQ(drivers::xml_id("-x", used), "n-x");
  // A name that sanitises onto an existing id still gets its own.
  EXPECT_EQ(drivers::xml_id("a b<c>&'", used), "a_b_c___-2");
}

TEST(VectorSvg, OutlinesAreStrokedNotFilled) {
  const std::string dir = temp_dir();
  drivers::DriverOptions o;
  o.outlines = true;
  const std::string path = svg_of(kCases[1], dir, o);
  EXPECT_EQ(run_shell("xmllint --noout '" + path + "'").exit_code, 0);
  EXPECT_EQ(xpath(path, "count(//*[local-name()='g'][@fill='none'][@stroke])"), "1");
  EXPECT_EQ(xpath(path, "count(//*[local-name()='path'][@fill])"), "0");
}

}  // namespace
}  // namespace catoptric::test
