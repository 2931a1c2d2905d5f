// The SVG driver: xmllint accepts every fixture's file, rsvg-convert rasterises it within
// 2/255 mean absolute difference of the PNG driver's picture (exact area coverage), groups
// and ids follow the reflection tree, and phong fields become flat pieces (no bitmap).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <regex>
#include <set>

#include "drivers_vector/vector_test_support.hpp"
#include "fixtures/forest_fixtures.hpp"
#include "svg/driver_svg.hpp"
#include "svg/svg_text.hpp"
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

// The element count the driver warns by (librsvg's limit, kLibrsvgElementLimit) is the count
// xmllint finds, on every fixture's file, the phong one with its masks and gradients among them.
TEST(VectorSvg, ElementCountIsXmllints) {
  const std::string dir = temp_dir();
  for (const Case& c : kCases) {
    const std::string path = svg_of(c, dir);
    const std::string n = xpath(path, "count(//*)");
    ASSERT_FALSE(n.empty()) << c.name;
    EXPECT_EQ(drivers::count_svg_elements(read_file(path)), size_t(std::stoull(n))) << c.name;
  }
  EXPECT_EQ(drivers::count_svg_elements("<?xml version=\"1.0\"?><!-- x --><a><b/><c></c></a>"), 3u);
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

// Curves as lines (DriverOptions::svg_flatness): the polyline written for a loop of cubics lies
// within the flatness (plus the hundredth its points are rounded to) of the curve, both ways:
// every vertex near the curve and every point of the curve near the polyline.
TEST(VectorSvg, CurvesAreWrittenAsLinesWithinTheFlatness) {
  drivers::VectorPage page;  // identity: device units are image-plane units
  // A circle of radius 100 from four cubics, and a loop with an S-bend and a sharp hairpin.
  const double k = 0.5522847498 * 100;
  using forest::Bezier;
  const std::vector<std::vector<Bezier>> loops = {
      {{{{100, 0}, {100, k}, {k, 100}, {0, 100}}},
       {{{0, 100}, {-k, 100}, {-100, k}, {-100, 0}}},
       {{{-100, 0}, {-100, -k}, {-k, -100}, {0, -100}}},
       {{{0, -100}, {k, -100}, {100, -k}, {100, 0}}}},
      {{{{300, 0}, {420, 90}, {180, 110}, {300, 200}}},
       {{{300, 200}, {500, 200}, {250, -30}, {300, 0}}}},
  };
  for (double flatness : {1.0 / 16, 0.25, 2.0}) {
    SCOPED_TRACE(flatness);
    const std::string d = drivers::path_data(page, loops, flatness);
    EXPECT_EQ(d.find('c'), std::string::npos) << "a cubic left in " << d.substr(0, 80);
    // The polylines back from "M x,y l dx,dy dx,dy ... Z".
    std::vector<std::vector<forest::Point>> polys;
    const std::regex num(R"([MlZ]|-?[0-9]+(\.[0-9]+)?)");
    std::vector<std::string> tok;
    for (auto it = std::sregex_iterator(d.begin(), d.end(), num); it != std::sregex_iterator(); ++it)
      tok.push_back(it->str());
    forest::Point at{0, 0};
    for (size_t i = 0; i < tok.size();) {
      if (tok[i] == "M") {
        at = {std::stod(tok[i + 1]), std::stod(tok[i + 2])};
        polys.push_back({at});
        i += 3;
      } else if (tok[i] == "Z") {
        polys.back().push_back(polys.back().front());
        ++i;
      } else if (tok[i] == "l") {
        ++i;
      } else {
        at = {at.x + std::stod(tok[i]), at.y + std::stod(tok[i + 1])};
        polys.back().push_back(at);
        i += 2;
      }
    }
    ASSERT_EQ(polys.size(), loops.size());
    const double slack = 0.0071 + 1e-9;  // each vertex rounded to hundredths
    for (size_t l = 0; l < loops.size(); ++l) {
      std::vector<forest::Point> curve;
      for (const Bezier& b : loops[l])
        for (int j = 0; j <= 4000; ++j) curve.push_back(forest::bezier_point(b, j / 4000.0));
      auto distance = [](forest::Point q, const std::vector<forest::Point>& pl) {
        double best = HUGE_VAL;
        for (size_t e = 0; e + 1 < pl.size(); ++e)
          best = std::min(best, distance_to_segment(q, pl[e], pl[e + 1]));
        return best;
      };
      double worst = 0;
      for (const forest::Point& q : curve) worst = std::max(worst, distance(q, polys[l]));
      EXPECT_LE(worst, flatness + slack) << "loop " << l;
      // Not far finer than asked either (the bound is within a factor of a few of the truth).
      EXPECT_GE(worst, flatness / 8) << "loop " << l;
      // The dense samples' own chords are within 1e-5 of the curve.
      for (const forest::Point& v : polys[l])
        EXPECT_LE(distance(v, curve), slack + 1e-5) << "vertex off the curve in loop " << l;
    }
  }
  // 0 keeps the cubics.
  EXPECT_NE(drivers::path_data(page, loops, 0).find('c'), std::string::npos);
}

}  // namespace
}  // namespace catoptric::test
