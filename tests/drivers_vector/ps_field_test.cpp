// The pdf driver's PostScript calculator functions (drivers/pdf/ps_field.hpp), run by an
// independent PostScript interpreter (Ghostscript), against the forest's exact field
// (forest/shading_field.hpp, itself tested against the CTM's chain shading).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "drivers_vector/viewer_support.hpp"
#include "forest/shading_field.hpp"
#include "methods/ctm/ctm_build.hpp"
#include "methods/ctm/forest_convert.hpp"
#include "pdf/ps_field.hpp"
#include "pdf/ps_stack.hpp"
#include "scene/random_scene.hpp"
#include "scene/scene_load.hpp"
#include "test_support.hpp"

namespace catoptric::test {
namespace {

// Evaluates each node's program at `points` with gs; returns r g b per point and node. Limb
// estimates have none: the driver paints them flat (drivers/common/paint_plan.cpp), and their
// strings repeat S0, a chain no ray follows (a bounce off a sphere from its own surface).
std::vector<double> run_programs(const forest::Forest& f,
                                 const std::vector<forest::Point>& points) {
  std::ostringstream ps;
  ps.precision(17);
  for (uint32_t n = 0; n < f.nodes.size(); ++n) {
    if (f.is_estimate(n)) continue;
    ps << "/f " << drivers::ps_field_program(f, n) << " def\n";
    for (const forest::Point& p : points) ps << p.x << " " << p.y << " f 3 array astore ==\n";
  }
  const std::string dir = temp_dir(), file = dir + "/fields.ps";
  write_file(file, ps.str());
  const RunResult r = run_shell("gs -q -dNODISPLAY -dBATCH -dNOPAUSE -dSAFER '" + file + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out.substr(r.out.size() > 1500 ? r.out.size() - 1500 : 0);
  std::vector<double> out;
  std::istringstream in(r.out);
  std::string token;
  while (in >> token) {
    std::string t;
    for (char c : token)
      if (c != '[' && c != ']') t += c;
    if (!t.empty()) out.push_back(std::stod(t));
  }
  return out;
}

void expect_programs_match_the_field(const forest::Forest& f) {
  ASSERT_TRUE(f.shading.has_value());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(-f.camera.half_width, f.camera.half_width),
      uy(-f.camera.half_height, f.camera.half_height);
  std::vector<forest::Point> points;
  for (int k = 0; k < 60; ++k) points.push_back({ux(rng), uy(rng)});
  const std::vector<double> got = run_programs(f, points);
  size_t fields = 0;
  for (uint32_t n = 0; n < f.nodes.size(); ++n) fields += !f.is_estimate(n);
  ASSERT_EQ(got.size(), 3 * points.size() * fields);
  double worst = 0;
  size_t i = 0;
  for (uint32_t n = 0; n < f.nodes.size(); ++n) {
    if (f.is_estimate(n)) continue;  // painted flat: its chain has no field to match
    EXPECT_LE(drivers::ps_field_stack_depth(f, n), 100u) << "viewers allow 100 stack entries";
    for (const forest::Point& p : points) {
      const forest::Colour c = forest::shading_field(f, n, p.x, p.y);
      for (double want : {c.r, c.g, c.b}) worst = std::max(worst, std::abs(got[i++] - want));
    }
  }
  // gs computes in single precision.
  EXPECT_LT(worst, 2e-4) << "over " << f.nodes.size() << " nodes";
}

// Numbers as the PDF interpreters take them: no exponent, at most kPsNumberChars characters
// (Ghostscript's PDF interpreter drops a function with one of 17), and as close to the value as
// that allows: 12 decimals, fewer only as the integer part grows.
TEST(VectorPsField, NumbersFitThePdfInterpreters) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> exponent(-9, 11.9), sign(-1, 1);
  for (int k = 0; k < 20000; ++k) {
    const double v = std::copysign(std::pow(10.0, exponent(rng)), sign(rng));
    const std::string s = drivers::ps_number(v);
    ASSERT_LE(int(s.size()), drivers::kPsNumberChars) << s;
    ASSERT_EQ(s.find_first_of("eE"), std::string::npos) << s;
    const double back = std::stod(s);
    const double mag = std::fabs(v);
    const int int_digits = mag < 1 ? 1 : int(std::floor(std::log10(mag))) + 1;
    // Half the last decimal, plus the doubles' own rounding of v and of the text read back.
    ASSERT_LE(std::fabs(back - v), 0.5 * std::pow(10.0, -std::min(12, 13 - int_digits)) + 1e-15 * mag)
        << v << " written " << s;
  }
  EXPECT_EQ(drivers::ps_number(2435.820023479206), "2435.820023479");
  EXPECT_EQ(drivers::ps_number(-9.9999999999999), "-10");
  EXPECT_EQ(drivers::ps_number(-0.0), "0");
}

TEST(VectorPsField, GhostscriptEvaluatesThePhongPairFieldsAsTheForest) {
  require_viewer(Viewer::kGhostscript);
  const Scene s = load_scene_file(source_path("samples/phong-pair.json")).scene;
  expect_programs_match_the_field(ctm_to_forest(s, ctm_build(s, CtmOptions{})));
}

TEST(VectorPsField, GhostscriptEvaluatesARandomPhongSceneAsTheForest) {
  require_viewer(Viewer::kGhostscript);
  RandomSceneOptions o;
  o.spheres = 6, o.max_depth = 2, o.width = 512, o.height = 384;
  Scene s = random_scene(13, o);
  s.shading = Shading::kPhong;
  s.lights = {{normalize(Vec3{1, 2, 3}), {0.9, 0.9, 0.85}},
              {normalize(Vec3{-2, 0.5, 1}), {0.2, 0.2, 0.3}}};
  for (Sphere& sp : s.spheres) sp.specular = 0.5, sp.shininess = 30;
  expect_programs_match_the_field(ctm_to_forest(s, ctm_build(s, CtmOptions{})));
}

}  // namespace
}  // namespace catoptric::test
