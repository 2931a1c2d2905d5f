// Every validation rule of the scene format, each with a bad scene: the message must name the
// file, the JSON path of the offending value and the reason.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "scene/scene_load.hpp"

namespace catoptric {
namespace {

using nlohmann::json;

json good_scene() {
  return json::parse(R"({
    "format": "catoptric-scene/1",
    "camera": {"projection": "perspective", "eye": [0, 0, 10], "look_at": [0, 0, 0],
               "up": [0, 1, 0], "fov_deg": 40},
    "image": {"width": 64, "height": 48},
    "background": [0, 0, 0], "max_depth": 3, "shading": "flat",
    "spheres": [
      {"name": "A", "center": [-1.2, 0, 0], "radius": 1.0, "color": [0.8, 0.2, 0.2], "reflectance": 0.6},
      {"name": "B", "center": [1.3, 0.2, -0.5], "radius": 0.9, "color": [0.2, 0.3, 0.9], "reflectance": 0.5}
    ]})");
}

// Expects parse_scene to refuse `text` with a message holding every fragment.
void expect_refused(const std::string& text, std::initializer_list<std::string> fragments) {
  try {
    parse_scene(text, "bad.json");
    ADD_FAILURE() << "accepted: " << text;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind("bad.json: ", 0), 0u) << msg;
    for (const std::string& f : fragments)
      EXPECT_NE(msg.find(f), std::string::npos) << "'" << f << "' not in: " << msg;
  }
}

void expect_refused(const json& j, std::initializer_list<std::string> fragments) {
  expect_refused(j.dump(), fragments);
}

TEST(SceneValidation, GoodSceneLoadsWithDefaults) {
  json j = good_scene();
  j.erase("format");
  j.erase("background");
  j["camera"].erase("up");
  j["camera"].erase("projection");
  j["camera"].erase("fov_deg");
  j["spheres"][1].erase("name");
  j["spheres"][1].erase("reflectance");
  const Scene s = parse_scene(j.dump(), "good.json").scene;
  EXPECT_EQ(s.camera.projection, Projection::kPerspective);
  EXPECT_EQ(s.camera.fov_deg, 40.0);
  EXPECT_EQ(s.camera.up, Vec3(0, 1, 0));
  EXPECT_EQ(s.spheres[1].name, "S1");
  EXPECT_EQ(s.spheres[1].reflectance, 0.0);
  EXPECT_EQ(s.background, Rgb(0.0));
  j.erase("image");
  j.erase("max_depth");
  j.erase("shading");
  const Scene d = parse_scene(j.dump(), "good.json").scene;
  EXPECT_EQ(d.width, 512);
  EXPECT_EQ(d.height, 512);
  EXPECT_EQ(d.max_depth, 3);
  EXPECT_EQ(d.shading, Shading::kFlat);
}

TEST(SceneValidation, MalformedJsonNamesLineAndColumn) {
  expect_refused(std::string("{\n  \"camera\": {\n    \"eye\": [0, 0, 10,]\n"),
                 {"malformed JSON", "line 3"});
  expect_refused(std::string(""), {"malformed JSON"});
  expect_refused(std::string("[1, 2"), {"malformed JSON"});
}

TEST(SceneValidation, RootMustBeObject) {
  expect_refused(std::string("[1]"), {"$", "must be an object"});
}

TEST(SceneValidation, MissingRequiredFields) {
  json j = good_scene();
  j.erase("camera");
  expect_refused(j, {"$", "missing required field \"camera\""});
  j = good_scene();
  j.erase("spheres");
  expect_refused(j, {"missing required field \"spheres\""});
  j = good_scene();
  j["camera"].erase("eye");
  expect_refused(j, {"$.camera", "\"eye\""});
  j = good_scene();
  j["camera"].erase("look_at");
  expect_refused(j, {"$.camera", "\"look_at\""});
  for (const char* f : {"center", "radius", "color"}) {
    j = good_scene();
    j["spheres"][1].erase(f);
    expect_refused(j, {"$.spheres[1]", std::string("\"") + f + "\""});
  }
  j = good_scene();
  j["camera"]["projection"] = "orthographic";
  expect_refused(j, {"$.camera", "\"height\"", "orthographic"});
  j = good_scene();
  j["shading"] = "phong";
  j["lights"] = json::array({json::object({{"color", {1, 1, 1}}})});
  expect_refused(j, {"$.lights[0]", "\"direction\""});
}

TEST(SceneValidation, WrongTypes) {
  json j = good_scene();
  j["spheres"][0]["radius"] = "1";
  expect_refused(j, {"$.spheres[0].radius", "must be a number", "a string"});
  j = good_scene();
  j["camera"]["eye"] = {0, 0};
  expect_refused(j, {"$.camera.eye", "3 numbers"});
  j = good_scene();
  j["camera"]["eye"] = {0, true, 1};
  expect_refused(j, {"$.camera.eye[1]", "must be a number", "boolean"});
  j = good_scene();
  j["image"]["width"] = 64.5;
  expect_refused(j, {"$.image.width", "integer"});
  j = good_scene();
  j["spheres"] = json::object();
  expect_refused(j, {"$.spheres", "array"});
  j = good_scene();
  j["spheres"][0]["name"] = 7;
  expect_refused(j, {"$.spheres[0].name", "string"});
  j = good_scene();
  j["camera"]["projection"] = "fisheye";
  expect_refused(j, {"$.camera.projection", "fisheye"});
  j = good_scene();
  j["shading"] = "gouraud";
  expect_refused(j, {"$.shading", "gouraud"});
  j = good_scene();
  j["spheres"][1] = 3;
  expect_refused(j, {"$.spheres[1]", "object"});
}

TEST(SceneValidation, NonFiniteNumbers) {
  // JSON has no NaN or infinity literals; an overflowing literal is how one sneaks in.
  std::string text = good_scene().dump();
  const std::string from = "\"radius\":1.0";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "\"radius\":1e999");
  expect_refused(text, {"$.spheres[0].radius", "finite"});
  expect_refused(
      std::string(R"({"camera": {"eye": [0, 0, NaN], "look_at": [0,0,0]}, "spheres": []})"),
      {"malformed JSON"});
}

TEST(SceneValidation, UnknownFieldsAtEveryLevel) {
  json j = good_scene();
  j["spheres"][1]["radious"] = 1;
  expect_refused(j, {"$.spheres[1].radious", "unknown field"});
  j = good_scene();
  j["camera"]["fov"] = 30;
  expect_refused(j, {"$.camera.fov", "unknown field"});
  j = good_scene();
  j["image"]["depth"] = 8;
  expect_refused(j, {"$.image.depth", "unknown field"});
  j = good_scene();
  j["maxdepth"] = 3;
  expect_refused(j, {"$.maxdepth", "unknown field"});
  j = good_scene();
  j["shading"] = "phong";
  j["lights"] = json::array({json::object({{"direction", {0, 0, 1}}, {"colour", {1, 1, 1}}})});
  expect_refused(j, {"$.lights[0].colour", "unknown field"});
}

TEST(SceneValidation, DuplicateKeysAreRefused) {
  std::string text = good_scene().dump();
  const std::string from = "\"radius\":0.9";
  text.replace(text.find(from), from.size(), "\"radius\":0.9,\"radius\":5");
  expect_refused(text, {"$.spheres[1].radius", "duplicate key"});
}

TEST(SceneValidation, RadiusReflectanceColourRanges) {
  for (double r : {0.0, -1.0}) {
    json j = good_scene();
    j["spheres"][1]["radius"] = r;
    expect_refused(j, {"$.spheres[1].radius", "> 0"});
  }
  for (double k : {-0.01, 1.01}) {
    json j = good_scene();
    j["spheres"][0]["reflectance"] = k;
    expect_refused(j, {"$.spheres[0].reflectance", "[0, 1]"});
  }
  json j = good_scene();
  j["spheres"][0]["color"] = {0.1, -0.2, 0.3};
  expect_refused(j, {"$.spheres[0].color[1]", ">= 0"});
  j = good_scene();
  j["background"] = {0, 0, -1};
  expect_refused(j, {"$.background[2]", ">= 0"});
  j = good_scene();
  j["shading"] = "phong";
  j["spheres"][0]["specular"] = -1;
  expect_refused(j, {"$.spheres[0].specular", ">= 0"});
  j = good_scene();
  j["shading"] = "phong";
  j["ambient"] = -0.1;
  expect_refused(j, {"$.ambient", ">= 0"});
  j = good_scene();
  j["image"]["height"] = 0;
  expect_refused(j, {"$.image.height", "[1,"});
}

TEST(SceneValidation, IntersectingOrTouchingSpheresNameBothAndDistances) {
  json j = good_scene();
  j["spheres"][1]["center"] = {0.5, 0, 0};  // distance 1.7 < 1.9
  expect_refused(j, {"\"A\"", "\"B\"", "intersect", "1.7", "1.9"});
  j = good_scene();
  j["spheres"][0]["center"] = {-1, 0, 0};
  j["spheres"][1]["center"] = {1, 0, 0};
  j["spheres"][1]["radius"] = 1.0;  // distance 2 == 1 + 1
  expect_refused(j, {"\"A\"", "\"B\"", "touch", "2"});
}

// The loader finds touching pairs through box intersection and repeated names through a map;
// both must report what a scan of every pair reports: the first pair in (i, j > i) order, the
// first repeat with its first place. Random scenes of up to 3 000 spheres, some touching exactly
// (centres a radius sum apart along an axis, and along a diagonal where rounding decides), some
// intersecting, some with repeated names, some with none of these.
TEST(SceneValidation, ManySpheresReportTheFirstBadPairAsAScanWould) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0, 1);
  int refused = 0;
  for (int trial = 0; trial < 60; ++trial) {
    json j = good_scene();
    j["camera"]["eye"] = {0, 0, 1000};
    json spheres = json::array();
    const int n = 2 + int(u(rng) * (trial % 3 == 0 ? 3000 : 200));
    std::vector<Vec3> c(n);
    std::vector<double> r(n);
    std::vector<std::string> names(n);
    for (int i = 0; i < n; ++i) {
      // A lattice of spacing 3 with radii under 1: apart, unless planted below.
      c[i] = Vec3(3.0 * (i % 17), 3.0 * ((i / 17) % 17), 3.0 * (i / 289)) +
             Vec3(0.5 * u(rng), 0.5 * u(rng), 0.5 * u(rng));
      r[i] = 0.3 + 0.6 * u(rng);
      names[i] = "S" + std::to_string(i);
    }
    const int planted = int(u(rng) * 4);
    for (int k = 0; k < planted && n > 2; ++k) {
      const int a = int(u(rng) * n), b = int(u(rng) * n);
      if (a == b) continue;
      const int kind = int(u(rng) * 4);
      if (kind == 0) c[b] = c[a] + Vec3(r[a] + r[b], 0, 0);                   // touching along x
      if (kind == 1) c[b] = c[a] + (r[a] + r[b]) * normalize(Vec3(1, 2, 3));  // touching, rounded
      if (kind == 2) c[b] = c[a] + Vec3(0, 0.5 * (r[a] + r[b]), 0);           // intersecting
      if (kind == 3) names[b] = names[a];                                     // a repeated name
    }
    for (int i = 0; i < n; ++i)
      spheres.push_back({{"name", names[i]},
                         {"center", {c[i].x, c[i].y, c[i].z}},
                         {"radius", r[i]},
                         {"color", {0.5, 0.5, 0.5}}});
    j["spheres"] = spheres;
    // What the scan of every pair says, in the loader's order of checks: names, then pairs.
    std::string expected;
    for (int i = 0; i < n && expected.empty(); ++i)
      for (int k = 0; k < i && expected.empty(); ++k)
        if (names[i] == names[k])
          expected = "$.spheres[" + std::to_string(i) + "].name: duplicate sphere name \"" +
                     names[i] + "\" (also $.spheres[" + std::to_string(k) + "])";
    for (int i = 0; i < n && expected.empty(); ++i)
      for (int k = i + 1; k < n && expected.empty(); ++k)
        if (length(c[i] - c[k]) <= r[i] + r[k])
          expected = "$.spheres[" + std::to_string(k) + "]: spheres \"" + names[i] +
                     "\" ($.spheres[" + std::to_string(i) + "]) and \"" + names[k] + "\"";
    try {
      parse_scene(j.dump(), "many.json");
      EXPECT_TRUE(expected.empty())
          << "trial " << trial << ": accepted, but a scan says " << expected;
    } catch (const InputError& e) {
      ++refused;
      EXPECT_FALSE(expected.empty()) << "trial " << trial << ": " << e.what();
      EXPECT_EQ(std::string(e.what()).rfind("many.json: " + expected, 0), 0u)
          << "trial " << trial << ": " << e.what() << "\nexpected: " << expected;
    }
  }
  EXPECT_GT(refused, 20);
  EXPECT_LT(refused, 60);
}

TEST(SceneValidation, EyeInsideOrOnSphere) {
  json j = good_scene();
  j["camera"]["eye"] = {-1.2, 0, 0.5};
  expect_refused(j, {"$.camera.eye", "inside", "\"A\""});
  j = good_scene();
  j["camera"]["eye"] = {-1.2, 0, 1.0};
  expect_refused(j, {"$.camera.eye", " on ", "\"A\""});
  // An orthographic eye is the image plane's centre, not a viewpoint: no such rule.
  j["camera"]["projection"] = "orthographic";
  j["camera"].erase("fov_deg");
  j["camera"]["height"] = 4;
  EXPECT_NO_THROW(parse_scene(j.dump(), "ok.json"));
}

TEST(SceneValidation, CameraRules) {
  json j = good_scene();
  j["camera"]["up"] = {0, 0, -2};  // parallel to the view direction
  expect_refused(j, {"$.camera.up", "parallel"});
  j["camera"]["up"] = {0, 0, 0};
  expect_refused(j, {"$.camera.up", "parallel"});
  j = good_scene();
  j["camera"]["look_at"] = {0, 0, 10};
  expect_refused(j, {"$.camera.look_at", "equals camera.eye"});
  for (double fov : {0.0, 180.0, -5.0, 200.0}) {
    j = good_scene();
    j["camera"]["fov_deg"] = fov;
    expect_refused(j, {"$.camera.fov_deg", "(0, 180)"});
  }
  j = good_scene();
  j["camera"]["projection"] = "orthographic";
  j["camera"]["height"] = 0;
  expect_refused(j, {"$.camera.height", "> 0"});
}

TEST(SceneValidation, NamesAndDepth) {
  json j = good_scene();
  j["spheres"][1]["name"] = "A";
  expect_refused(j, {"$.spheres[1].name", "duplicate sphere name \"A\"", "$.spheres[0]"});
  j = good_scene();
  j["spheres"][0].erase("name");  // default S0
  j["spheres"][1]["name"] = "S0";
  expect_refused(j, {"$.spheres[1].name", "duplicate", "S0"});
  for (int d : {-1, 17}) {
    j = good_scene();
    j["max_depth"] = d;
    expect_refused(j, {"$.max_depth", "0..16"});
  }
  j = good_scene();
  j["spheres"] = json::array();
  expect_refused(j, {"$.spheres", "at least one"});
  j = good_scene();
  j["format"] = "catoptric-scene/2";
  expect_refused(j, {"$.format", "catoptric-scene/2"});
}

TEST(SceneValidation, PhongOnlyFieldsInFlatSceneWarn) {
  json j = good_scene();
  j["ambient"] = 0.2;
  j["spheres"][0]["shininess"] = 10;
  const LoadedScene l = parse_scene(j.dump(), "w.json");
  ASSERT_EQ(l.warnings.size(), 2u);
  EXPECT_NE(l.warnings[0].find("$.ambient"), std::string::npos);
  EXPECT_NE(l.warnings[1].find("$.spheres[0].shininess"), std::string::npos);
}

TEST(SceneValidation, RoundTripThroughJson) {
  json j = good_scene();
  j["shading"] = "phong";
  j["lights"] = json::array({json::object({{"direction", {1, 2, 3}}, {"color", {0.5, 0.5, 0.5}}})});
  const Scene a = parse_scene(j.dump(), "a.json").scene;
  const Scene b = parse_scene(scene_to_json(a), "b.json").scene;
  ASSERT_EQ(a.spheres.size(), b.spheres.size());
  for (size_t i = 0; i < a.spheres.size(); ++i) {
    EXPECT_EQ(a.spheres[i].center, b.spheres[i].center);
    EXPECT_EQ(a.spheres[i].radius, b.spheres[i].radius);
    EXPECT_EQ(a.spheres[i].name, b.spheres[i].name);
  }
  EXPECT_EQ(a.lights[0].direction, b.lights[0].direction);
  EXPECT_EQ(a.camera.eye, b.camera.eye);
}

}  // namespace
}  // namespace catoptric
