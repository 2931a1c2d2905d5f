// The POV-Ray converter: its text for known cameras (worked out by hand below), and its pictures
// through POV-Ray (a third-party tracer, installed by scripts/setup-deps.sh) against the
// reference tracer. Without povray that check is skipped on a developer's machine but fails
// under CI=true, so CI can never pass without it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <regex>

#include "raster/png_read.hpp"
#include "scene/pov_export.hpp"
#include "raster/image_compare.hpp"
#include "methods/method.hpp"
#include "methods/rt/rt_method.hpp"
#include "scene/scene_load.hpp"
#include "test_support.hpp"

namespace catoptric {
namespace {

Scene sample(const std::string& name) {
  return load_scene_file(test::source_path("samples/" + name + ".json")).scene;
}

// The three numbers after `key <` in the text.
Vec3 vector_after(const std::string& text, const std::string& key) {
  const std::regex re(key + " <([^,>]+), ([^,>]+), ([^,>]+)>");
  std::smatch m;
  EXPECT_TRUE(std::regex_search(text, m, re)) << key;
  if (m.empty()) return Vec3(NAN);
  return {std::stod(m[1]), std::stod(m[2]), std::stod(m[3])};
}

void expect_near(const Vec3& a, const Vec3& b, const char* what) {
  EXPECT_NEAR(a.x, b.x, 1e-15) << what;
  EXPECT_NEAR(a.y, b.y, 1e-15) << what;
  EXPECT_NEAR(a.z, b.z, 1e-15) << what;
}

TEST(PovExport, TwoSpheresCameraAndFlatFinish) {
  // eye (0,0,10) towards the origin, up y: f = -z, r = f x up = +x, u = r x f = +y;
  // h = tan(20 deg), w = h * 1024/768; right = 2w r, up = 2h u.
  const std::string t = pov_scene_text(sample("two-spheres"));
  const double h = std::tan(20.0 * std::acos(-1.0) / 180.0);
  EXPECT_NE(t.find("perspective"), std::string::npos);
  expect_near(vector_after(t, "location"), {0, 0, 10}, "location");
  expect_near(vector_after(t, "direction"), {0, 0, -1}, "direction");
  expect_near(vector_after(t, "right"), {2 * h * 4 / 3, 0, 0}, "right");
  expect_near(vector_after(t, "  up"), {0, 2 * h, 0}, "up");
  EXPECT_EQ(t.find("look_at"), std::string::npos);  // POV-Ray would recompute the vectors
  // d = 3 mirror levels after the eye ray (POV-Ray's level 1).
  EXPECT_NE(t.find("max_trace_level 4\n"), std::string::npos);
  EXPECT_NE(t.find("adc_bailout 0\n"), std::string::npos);
  EXPECT_NE(t.find("assumed_gamma 1.0\n"), std::string::npos);
  EXPECT_NE(t.find("ambient 1\n      diffuse 0\n"), std::string::npos);
  EXPECT_NE(t.find("reflection { 0.59999999999999998 }"), std::string::npos);
  EXPECT_NE(t.find("background { color rgb <0, 0, 0> }"), std::string::npos);
  EXPECT_EQ(t.find("light_source"), std::string::npos);
  // --depth overrides the scene's.
  EXPECT_NE(pov_scene_text(sample("two-spheres"), 0).find("max_trace_level 1\n"),
            std::string::npos);
}

TEST(PovExport, TiltedAndOrthographicCameras) {
  {
    // five-balls: eye (0,-1.5,9) -> origin: f = (0, 1.5, -9)/|.|, r = +x, u = (0, -f.z, f.y).
    const std::string t = pov_scene_text(sample("five-balls"));
    const double n = std::sqrt(1.5 * 1.5 + 81), fy = 1.5 / n, fz = -9 / n;
    const double h = std::tan(19.0 * std::acos(-1.0) / 180.0);
    expect_near(vector_after(t, "direction"), {0, fy, fz}, "direction");
    expect_near(vector_after(t, "right"), {2 * h, 0, 0}, "right");
    expect_near(vector_after(t, "  up"), {0, -2 * h * fz, 2 * h * fy}, "up");
    expect_near(vector_after(t, "background \\{ color rgb"), {0.05, 0.05, 0.08}, "background");
  }
  {
    // orthographic, height 6 at 600 x 400: right = 2 * 4.5 x, up = 6 y, origin moves.
    const std::string t = pov_scene_text(sample("orthographic"));
    EXPECT_NE(t.find("orthographic\n"), std::string::npos);
    expect_near(vector_after(t, "right"), {9, 0, 0}, "right");
    expect_near(vector_after(t, "  up"), {0, 6, 0}, "up");
  }
  {
    // phong: lights along their directions, no shadows, the scene's coefficients.
    const std::string t = pov_scene_text(sample("phong-pair"));
    EXPECT_NE(t.find("parallel"), std::string::npos);
    EXPECT_NE(t.find("no_shadow"), std::string::npos);
    EXPECT_NE(t.find("phong 0.59999999999999998"), std::string::npos);
    EXPECT_NE(t.find("phong_size 40"), std::string::npos);
    EXPECT_NE(t.find("ambient 0.10000000000000001"), std::string::npos);
  }
}

TEST(PovExport, RenderArguments) {
  const auto a = pov_render_args("in.pov", "out.png", 64, 48, PovAntialias{2, 3, 0.0}, 1);
  const std::string all = [&] {
    std::string s;
    for (const std::string& x : a) s += x + " ";
    return s;
  }();
  for (const char* want : {"+Iin.pov", "+Oout.png", "+W64", "+H48", "+FN16", "-UA",
                           "File_Gamma=1.0", "+A0.000000", "+AM2", "+R3", "-J"})
    EXPECT_NE(all.find(std::string(want) + " "), std::string::npos) << want << " in " << all;
  EXPECT_EQ(PovAntialias{}.label(), "none");
  EXPECT_EQ((PovAntialias{1, 3, 0.0}.label()), "AM1 R3");
}

Image render_rt(const Scene& s, int w, int h, int spp) {
  RenderRequest req;
  req.width = w;
  req.height = h;
  req.spp = spp;
  Image img(w, h);
  render_raytrace(s, req, img);
  return img;
}

Image render_pov(const Scene& s, int w, int h, const PovAntialias& aa) {
  const std::string dir = test::temp_dir();
  test::write_file(dir + "/s.pov", pov_scene_text(s));
  std::string cmd = "povray";
  for (const std::string& a : pov_render_args(dir + "/s.pov", dir + "/s.png", w, h, aa, 2))
    cmd += " '" + a + "'";
  const auto r = test::run_shell(cmd + " 2>&1");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  return read_png(dir + "/s.png");
}

// Through POV-Ray: one ray per pixel gives rt --spp 1's picture (the same rays, the same
// shading), and anti-aliased it meets the mean bar against rt --spp 16.
TEST(PovExport, PovRayRendersTheSpecsPicture) {
  if (test::run_shell("command -v povray >/dev/null 2>&1").exit_code != 0) {
    if (test::in_ci())
      FAIL() << "CI=true but povray is not installed (scripts/setup-deps.sh installs it)";
    GTEST_SKIP() << "povray is not installed (scripts/setup-deps.sh installs it)";
  }
  for (const char* name : {"two-spheres", "five-balls", "phong-pair", "orthographic"}) {
    const Scene s = sample(name);
    const int w = s.width >= s.height ? 96 : int(std::lround(96.0 * s.width / s.height));
    const int h = s.width >= s.height ? int(std::lround(96.0 * s.height / s.width)) : 96;
    const ImageDiff point =
        compare_images(render_pov(s, w, h, PovAntialias{}), render_rt(s, w, h, 1));
    EXPECT_LE(point.max_abs, 2.0 / 255) << name << ": " << point.summary();
    const ImageDiff aa =
        compare_images(render_pov(s, w, h, PovAntialias{2, 3, 0.0}), render_rt(s, w, h, 16));
    EXPECT_LE(aa.mean_abs, 1.0 / 255) << name << ": " << aa.summary();
    std::printf("%s at %dx%d: POV-Ray -A vs rt --spp 1: %s; +AM2 +R3 vs rt --spp 16: %s\n", name, w,
                h, point.summary().c_str(), aa.summary().c_str());
  }
}

}  // namespace
}  // namespace catoptric
