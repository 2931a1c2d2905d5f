#include "oracle/oracle_scene.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "scene/scene.hpp"  // only for from_engine's field copy

namespace catoptric::oracle {

using nlohmann::json;

namespace {

V3 vec(const json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
}

template <class T>
T value_or(const json& j, const char* key, T fallback) {
  return j.contains(key) ? j.at(key).get<T>() : fallback;
}
V3 vec_or(const json& j, const char* key, V3 fallback) {
  return j.contains(key) ? vec(j.at(key)) : fallback;
}

json arr(const V3& v) {
  return json::array({v.x, v.y, v.z});
}

}  // namespace

OScene parse_scene_json(const std::string& text) {
  const json doc = json::parse(text);
  OScene s;
  const json& cam = doc.at("camera");
  s.camera.orthographic = value_or<std::string>(cam, "projection", "perspective") == "orthographic";
  s.camera.eye = vec(cam.at("eye"));
  s.camera.look_at = vec(cam.at("look_at"));
  s.camera.up = vec_or(cam, "up", {0, 1, 0});
  s.camera.fov_deg = value_or(cam, "fov_deg", 40.0);
  s.camera.height = value_or(cam, "height", 0.0);
  if (doc.contains("image")) {
    s.width = value_or(doc.at("image"), "width", 512);
    s.height = value_or(doc.at("image"), "height", 512);
  }
  s.background = vec_or(doc, "background", {0, 0, 0});
  s.max_depth = value_or(doc, "max_depth", 3);
  s.phong = value_or<std::string>(doc, "shading", "flat") == "phong";
  s.ambient = value_or(doc, "ambient", 0.1);
  if (doc.contains("lights"))
    for (const json& l : doc.at("lights"))
      s.lights.push_back({vec(l.at("direction")), vec_or(l, "color", {1, 1, 1})});
  for (const json& j : doc.at("spheres")) {
    OSphere sp;
    sp.name = value_or<std::string>(j, "name", "S" + std::to_string(s.spheres.size()));
    sp.center = vec(j.at("center"));
    sp.radius = j.at("radius").get<double>();
    sp.color = vec(j.at("color"));
    sp.reflectance = value_or(j, "reflectance", 0.0);
    sp.diffuse = value_or(j, "diffuse", 1.0);
    sp.specular = value_or(j, "specular", 0.0);
    sp.shininess = value_or(j, "shininess", 32.0);
    s.spheres.push_back(sp);
  }
  return s;
}

OScene load_scene_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("oracle: cannot read " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scene_json(ss.str());
}

std::string scene_json(const OScene& s) {
  json cam = {{"projection", s.camera.orthographic ? "orthographic" : "perspective"},
              {"eye", arr(s.camera.eye)},
              {"look_at", arr(s.camera.look_at)},
              {"up", arr(s.camera.up)}};
  if (s.camera.orthographic)
    cam["height"] = s.camera.height;
  else
    cam["fov_deg"] = s.camera.fov_deg;
  json doc = {{"format", "catoptric-scene/1"},
              {"camera", cam},
              {"image", {{"width", s.width}, {"height", s.height}}},
              {"background", arr(s.background)},
              {"max_depth", s.max_depth},
              {"shading", s.phong ? "phong" : "flat"}};
  if (s.phong) {
    doc["ambient"] = s.ambient;
    doc["lights"] = json::array();
    for (const OLight& l : s.lights)
      doc["lights"].push_back({{"direction", arr(l.direction)}, {"color", arr(l.color)}});
  }
  doc["spheres"] = json::array();
  for (const OSphere& sp : s.spheres) {
    json j = {{"name", sp.name},
              {"center", arr(sp.center)},
              {"radius", sp.radius},
              {"color", arr(sp.color)},
              {"reflectance", sp.reflectance}};
    if (s.phong)
      j.update({{"diffuse", sp.diffuse}, {"specular", sp.specular}, {"shininess", sp.shininess}});
    doc["spheres"].push_back(j);
  }
  // nlohmann writes doubles with the shortest representation that reads back exactly.
  return doc.dump(2);
}

OScene from_engine(const Scene& e) {
  OScene s;
  s.camera.orthographic = e.camera.projection == Projection::kOrthographic;
  s.camera.eye = e.camera.eye;
  s.camera.look_at = e.camera.look_at;
  s.camera.up = e.camera.up;
  s.camera.fov_deg = e.camera.fov_deg;
  s.camera.height = e.camera.height;
  s.width = e.width;
  s.height = e.height;
  s.background = e.background;
  s.max_depth = e.max_depth;
  s.phong = e.shading == Shading::kPhong;
  s.ambient = e.ambient;
  for (const Light& l : e.lights) s.lights.push_back({l.direction, l.color});
  for (const Sphere& sp : e.spheres)
    s.spheres.push_back({sp.name, sp.center, sp.radius, sp.color, sp.reflectance, sp.diffuse,
                         sp.specular, sp.shininess});
  return s;
}

}  // namespace catoptric::oracle
