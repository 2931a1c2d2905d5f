#include "scene/scene_load.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/box_pairs.hpp"
#include "core/error.hpp"

namespace catoptric {
namespace {

using nlohmann::json;

// Shortest text that reads back as the same double, so messages show 1.9, not 1.8999999999999999.
std::string fmt_num(double v) {
  char buf[32];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

// Walks the document with the JSON path of the current value at hand, so every message can
// name exactly where the problem is.
class Reader {
 public:
  Reader(std::string source, std::vector<std::string>* warnings)
      : source_(std::move(source)), warnings_(warnings) {}

  [[noreturn]] void fail(const std::string& path, const std::string& reason) const {
    throw InputError(source_ + ": " + path + ": " + reason);
  }
  void warn(const std::string& path, const std::string& reason) const {
    warnings_->push_back(source_ + ": " + path + ": " + reason);
  }

  const json& require_object(const json& v, const std::string& path) const {
    if (!v.is_object()) fail(path, "must be an object, got " + type_name(v));
    return v;
  }

  // Refuses members not in `allowed`, so a typo such as "radious" cannot pass silently.
  void check_fields(const json& obj, const std::string& path,
                    std::initializer_list<const char*> allowed) const {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
      bool known = false;
      for (const char* a : allowed) known = known || it.key() == a;
      if (!known) {
        std::string list;
        for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
        fail(path + "." + it.key(), "unknown field (allowed here: " + list + ")");
      }
    }
  }

  double number(const json& v, const std::string& path) const {
    if (!v.is_number()) fail(path, "must be a number, got " + type_name(v));
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(path, "must be a finite number");
    return d;
  }

  long long integer(const json& v, const std::string& path) const {
    const double d = number(v, path);
    if (v.is_number_float() && (std::floor(d) != d || std::fabs(d) > 9.0e15))
      fail(path, "must be an integer, got " + fmt_num(d));
    if (v.is_number_unsigned() && v.get<unsigned long long>() > 9000000000000000000ull)
      fail(path, "integer out of range");
    return v.is_number_float() ? static_cast<long long>(d) : v.get<long long>();
  }

  std::string string(const json& v, const std::string& path) const {
    if (!v.is_string()) fail(path, "must be a string, got " + type_name(v));
    return v.get<std::string>();
  }

  Vec3 vec3(const json& v, const std::string& path) const {
    if (!v.is_array() || v.size() != 3)
      fail(path, "must be an array of 3 numbers, got " +
                     (v.is_array() ? "an array of " + std::to_string(v.size()) : type_name(v)));
    return Vec3(number(v[0], path + "[0]"), number(v[1], path + "[1]"), number(v[2], path + "[2]"));
  }

  Rgb colour(const json& v, const std::string& path) const {
    const Vec3 c = vec3(v, path);
    for (int k = 0; k < 3; ++k)
      if (c[k] < 0) fail(path + "[" + std::to_string(k) + "]", "colour component must be >= 0, got " + fmt_num(c[k]));
    return c;
  }

  double non_negative(const json& v, const std::string& path) const {
    const double d = number(v, path);
    if (d < 0) fail(path, "must be >= 0, got " + fmt_num(d));
    return d;
  }

  static std::string type_name(const json& v) {
    if (v.is_null()) return "null";
    if (v.is_boolean()) return "a boolean";
    if (v.is_number()) return "a number";
    if (v.is_string()) return "a string";
    if (v.is_array()) return "an array";
    return "an object";
  }

 private:
  std::string source_;
  std::vector<std::string>* warnings_;
};

// nlohmann::json keeps the last of two equal keys silently; a scene with "radius" twice is
// refused instead. The callback tracks the JSON path of the key as it parses.
struct DuplicateKeyGuard {
  struct Frame {
    bool is_array = false;
    long index = -1;
    std::string key;
    std::set<std::string> keys;
  };
  std::vector<Frame> stack;
  std::string duplicate_path;

  std::string path() const {
    std::string p = "$";
    for (const Frame& f : stack) {
      if (f.is_array) {
        if (f.index >= 0) p += "[" + std::to_string(f.index) + "]";
      } else if (!f.key.empty()) {
        p += "." + f.key;
      }
    }
    return p;
  }
  void element_starts() {
    if (!stack.empty() && stack.back().is_array) ++stack.back().index;
  }
  bool operator()(int depth, json::parse_event_t event, json& parsed) {
    (void)depth;
    switch (event) {
      case json::parse_event_t::object_start:
        element_starts();
        stack.emplace_back().is_array = false;
        break;
      case json::parse_event_t::array_start:
        element_starts();
        stack.emplace_back().is_array = true;
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!stack.empty()) stack.pop_back();
        break;
      case json::parse_event_t::key: {
        Frame& f = stack.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second && duplicate_path.empty()) duplicate_path = path();
        break;
      }
      case json::parse_event_t::value:
        element_starts();
        break;
    }
    return true;
  }
};

std::string line_col(const std::string& text, size_t byte) {
  size_t line = 1, col = 1;
  for (size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

void read_camera(const Reader& rd, const json& cam, Scene& s) {
  const std::string P = "$.camera";
  rd.require_object(cam, P);
  rd.check_fields(cam, P, {"projection", "eye", "look_at", "up", "fov_deg", "height"});
  CameraSpec& c = s.camera;
  if (cam.contains("projection")) {
    const std::string p = rd.string(cam["projection"], P + ".projection");
    if (p == "perspective") c.projection = Projection::kPerspective;
    else if (p == "orthographic") c.projection = Projection::kOrthographic;
    else rd.fail(P + ".projection", "must be \"perspective\" or \"orthographic\", got \"" + p + "\"");
  }
  if (!cam.contains("eye")) rd.fail(P, "missing required field \"eye\"");
  if (!cam.contains("look_at")) rd.fail(P, "missing required field \"look_at\"");
  c.eye = rd.vec3(cam["eye"], P + ".eye");
  c.look_at = rd.vec3(cam["look_at"], P + ".look_at");
  if (cam.contains("up")) c.up = rd.vec3(cam["up"], P + ".up");
  const bool persp = c.projection == Projection::kPerspective;
  if (cam.contains("fov_deg")) {
    c.fov_deg = rd.number(cam["fov_deg"], P + ".fov_deg");
    if (!(c.fov_deg > 0 && c.fov_deg < 180))
      rd.fail(P + ".fov_deg", "must be in (0, 180) degrees, got " + fmt_num(c.fov_deg));
    if (!persp) rd.warn(P + ".fov_deg", "ignored: only used by the perspective projection");
  }
  if (cam.contains("height")) {
    c.height = rd.number(cam["height"], P + ".height");
    if (!(c.height > 0)) rd.fail(P + ".height", "must be > 0, got " + fmt_num(c.height));
    if (persp) rd.warn(P + ".height", "ignored: only used by the orthographic projection");
  } else if (!persp) {
    rd.fail(P, "missing field \"height\", required for the orthographic projection");
  }
  const Vec3 view = c.look_at - c.eye;
  if (view == Vec3(0.0)) rd.fail(P + ".look_at", "equals camera.eye: the view direction is undefined");
  // Parallel within a relative 1e-9 (an angle of 1e-9 rad) would leave the image basis
  // ill-conditioned, so that counts as parallel too.
  if (length(cross(view, c.up)) <= 1e-9 * length(view) * length(c.up))
    rd.fail(P + ".up", "is parallel to the view direction (look_at - eye), or zero");
}

void read_sphere(const Reader& rd, const json& js, size_t index, Scene& s) {
  const std::string P = "$.spheres[" + std::to_string(index) + "]";
  rd.require_object(js, P);
  rd.check_fields(js, P, {"name", "center", "radius", "color", "reflectance", "diffuse",
                          "specular", "shininess"});
  Sphere sp;
  sp.name = "S" + std::to_string(index);
  if (js.contains("name")) {
    sp.name = rd.string(js["name"], P + ".name");
    if (sp.name.empty()) rd.fail(P + ".name", "must not be empty (names spell reflection strings)");
  }
  for (const char* f : {"center", "radius", "color"})
    if (!js.contains(f)) rd.fail(P, std::string("missing required field \"") + f + "\"");
  sp.center = rd.vec3(js["center"], P + ".center");
  sp.radius = rd.number(js["radius"], P + ".radius");
  if (!(sp.radius > 0)) rd.fail(P + ".radius", "must be > 0, got " + fmt_num(sp.radius));
  sp.color = rd.colour(js["color"], P + ".color");
  if (js.contains("reflectance")) {
    sp.reflectance = rd.number(js["reflectance"], P + ".reflectance");
    if (!(sp.reflectance >= 0 && sp.reflectance <= 1))
      rd.fail(P + ".reflectance", "must be in [0, 1], got " + fmt_num(sp.reflectance));
  }
  const bool phong = s.shading == Shading::kPhong;
  auto phong_field = [&](const char* f, double& out) {
    if (!js.contains(f)) return;
    out = rd.non_negative(js[f], P + "." + f);
    if (!phong) rd.warn(P + "." + f, "ignored: only used by phong shading");
  };
  phong_field("diffuse", sp.diffuse);
  phong_field("specular", sp.specular);
  phong_field("shininess", sp.shininess);
  s.spheres.push_back(sp);
}

void read_lights(const Reader& rd, const json& jl, Scene& s) {
  const std::string P = "$.lights";
  if (!jl.is_array()) rd.fail(P, "must be an array, got " + Reader::type_name(jl));
  for (size_t i = 0; i < jl.size(); ++i) {
    const std::string Q = P + "[" + std::to_string(i) + "]";
    rd.require_object(jl[i], Q);
    rd.check_fields(jl[i], Q, {"direction", "color"});
    if (!jl[i].contains("direction")) rd.fail(Q, "missing required field \"direction\"");
    Light l;
    const Vec3 d = rd.vec3(jl[i]["direction"], Q + ".direction");
    if (d == Vec3(0.0)) rd.fail(Q + ".direction", "must not be the zero vector");
    l.direction = normalize(d);
    if (jl[i].contains("color")) l.color = rd.colour(jl[i]["color"], Q + ".color");
    s.lights.push_back(l);
  }
  if (s.shading != Shading::kPhong && !jl.empty()) rd.warn(P, "ignored: only used by phong shading");
}

// The first pair of spheres, in the order of a scan of every pair (smallest i, then smallest
// j > i), that intersect or touch (|c1 - c2| <= r1 + r2); {n, n} if none. CGAL's box
// intersection finds the pairs whose boxes meet in O(n log^3 n + pairs) instead of testing all
// n^2 / 2 (a 22 736-atom scene took 1.1 s to load), and each is tested as the scan tests it. The
// boxes are grown far beyond rounding, so that no pair the scan would report is missed.
std::pair<size_t, size_t> first_touching_pair(const std::vector<Sphere>& spheres) {
  const size_t n = spheres.size();
  std::vector<NumberedBox<3>> boxes;
  boxes.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const Sphere& sp = spheres[i];
    const double r = sp.radius * (1 + 1e-9) + 1e-12 * (std::fabs(sp.center.x) + std::fabs(sp.center.y) + std::fabs(sp.center.z));
    boxes.push_back({{sp.center.x - r, sp.center.y - r, sp.center.z - r}, {sp.center.x + r, sp.center.y + r, sp.center.z + r}, i});
  }
  // The pairs come sorted, so the first that touches is the scan's.
  for (const auto& [i, j] : meeting_boxes(boxes))
    if (length(spheres[i].center - spheres[j].center) <= spheres[i].radius + spheres[j].radius) return {i, j};
  return {n, n};
}

void check_geometry(const Reader& rd, const Scene& s) {
  const size_t n = s.spheres.size();
  // The first name seen twice, with its first place (what a scan of every earlier name finds).
  std::unordered_map<std::string, size_t> first_place;
  for (size_t i = 0; i < n; ++i) {
    const auto [it, fresh] = first_place.try_emplace(s.spheres[i].name, i);
    if (!fresh)
      rd.fail("$.spheres[" + std::to_string(i) + "].name",
              "duplicate sphere name \"" + s.spheres[i].name + "\" (also $.spheres[" + std::to_string(it->second) + "])");
  }
  if (const auto [i, j] = first_touching_pair(s.spheres); i < n) {
    const Sphere& a = s.spheres[i];
    const Sphere& b = s.spheres[j];
    const double d = length(a.center - b.center);
    rd.fail("$.spheres[" + std::to_string(j) + "]",
            "spheres \"" + a.name + "\" ($.spheres[" + std::to_string(i) + "]) and \"" + b.name + "\" ($.spheres[" +
                std::to_string(j) + "]) " + (d < a.radius + b.radius ? "intersect" : "touch") +
                ": centre distance " + fmt_num(d) + " <= r1 + r2 = " + fmt_num(a.radius + b.radius));
  }
  if (s.camera.projection == Projection::kPerspective) {
    for (size_t i = 0; i < n; ++i) {
      const double d = length(s.camera.eye - s.spheres[i].center);
      if (d <= s.spheres[i].radius)
        rd.fail("$.camera.eye", "the eye is " + std::string(d < s.spheres[i].radius ? "inside" : "on") +
                                    " sphere \"" + s.spheres[i].name + "\" ($.spheres[" +
                                    std::to_string(i) + "]): distance to its centre " +
                                    fmt_num(d) + " <= radius " + fmt_num(s.spheres[i].radius));
    }
  }
}

}  // namespace

LoadedScene parse_scene(const std::string& text, const std::string& source) {
  LoadedScene out;
  Reader rd(source, &out.warnings);
  DuplicateKeyGuard guard;
  json root;
  try {
    root = json::parse(text, std::ref(guard), /*allow_exceptions=*/true);
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    // nlohmann's text is "[json.exception.parse_error.101] parse error at line 1, column 2: ..."
    const auto colon = what.find(": ");
    throw InputError(source + ": malformed JSON at " + line_col(text, e.byte) + ": " +
                     (colon == std::string::npos ? what : what.substr(colon + 2)));
  } catch (const json::out_of_range& e) {
    // A literal such as 1e999 overflows a double; the guard knows where the parser was.
    throw InputError(source + ": " + guard.path() + ": number is not finite (it overflows a double)");
  }
  if (!guard.duplicate_path.empty()) rd.fail(guard.duplicate_path, "duplicate key");

  Scene& s = out.scene;
  rd.require_object(root, "$");
  rd.check_fields(root, "$", {"format", "camera", "image", "background", "max_depth", "shading",
                              "ambient", "lights", "spheres"});
  if (root.contains("format")) {
    const std::string f = rd.string(root["format"], "$.format");
    if (f != "catoptric-scene/1")
      rd.fail("$.format", "unsupported format \"" + f + "\" (this reader knows catoptric-scene/1)");
  }
  if (root.contains("shading")) {
    const std::string sh = rd.string(root["shading"], "$.shading");
    if (sh == "flat") s.shading = Shading::kFlat;
    else if (sh == "phong") s.shading = Shading::kPhong;
    else rd.fail("$.shading", "must be \"flat\" or \"phong\", got \"" + sh + "\"");
  }
  if (!root.contains("camera")) rd.fail("$", "missing required field \"camera\"");
  read_camera(rd, root["camera"], s);
  if (root.contains("image")) {
    const json& im = rd.require_object(root["image"], "$.image");
    rd.check_fields(im, "$.image", {"width", "height"});
    auto dim = [&](const char* f, int& out) {
      if (!im.contains(f)) return;
      const long long v = rd.integer(im[f], std::string("$.image.") + f);
      if (v < 1 || v > std::numeric_limits<int>::max())
        rd.fail(std::string("$.image.") + f, "must be an integer in [1, 2147483647], got " + std::to_string(v));
      out = int(v);
    };
    dim("width", s.width);
    dim("height", s.height);
  }
  if (root.contains("background")) s.background = rd.colour(root["background"], "$.background");
  if (root.contains("max_depth")) {
    const long long d = rd.integer(root["max_depth"], "$.max_depth");
    if (d < 0 || d > 16) rd.fail("$.max_depth", "must be an integer in 0..16, got " + std::to_string(d));
    s.max_depth = int(d);
  }
  if (root.contains("ambient")) {
    s.ambient = rd.non_negative(root["ambient"], "$.ambient");
    if (s.shading != Shading::kPhong) rd.warn("$.ambient", "ignored: only used by phong shading");
  }
  if (root.contains("lights")) read_lights(rd, root["lights"], s);
  if (!root.contains("spheres")) rd.fail("$", "missing required field \"spheres\"");
  const json& js = root["spheres"];
  if (!js.is_array()) rd.fail("$.spheres", "must be an array, got " + Reader::type_name(js));
  if (js.empty()) rd.fail("$.spheres", "must hold at least one sphere");
  for (size_t i = 0; i < js.size(); ++i) read_sphere(rd, js[i], i, s);
  check_geometry(rd, s);
  return out;
}

LoadedScene load_scene_file(const std::string& path) {
  std::string text;
  if (path == "-") {
    text.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
  } else {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open scene file");
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (in.bad()) throw InputError(path + ": read error");
  }
  return parse_scene(text, path == "-" ? "<stdin>" : path);
}

std::string scene_to_json(const Scene& s) {
  auto v3 = [](const Vec3& v) { return json::array({v.x, v.y, v.z}); };
  json cam = {{"projection", s.camera.projection == Projection::kPerspective ? "perspective" : "orthographic"},
              {"eye", v3(s.camera.eye)},
              {"look_at", v3(s.camera.look_at)},
              {"up", v3(s.camera.up)}};
  if (s.camera.projection == Projection::kPerspective) cam["fov_deg"] = s.camera.fov_deg;
  else cam["height"] = s.camera.height;
  json root = {{"format", "catoptric-scene/1"},
               {"camera", cam},
               {"image", {{"width", s.width}, {"height", s.height}}},
               {"background", v3(s.background)},
               {"max_depth", s.max_depth},
               {"shading", s.shading == Shading::kFlat ? "flat" : "phong"}};
  if (s.shading == Shading::kPhong) {
    root["ambient"] = s.ambient;
    json lights = json::array();
    for (const Light& l : s.lights) lights.push_back({{"direction", v3(l.direction)}, {"color", v3(l.color)}});
    root["lights"] = lights;
  }
  json spheres = json::array();
  for (const Sphere& sp : s.spheres) {
    json j = {{"name", sp.name}, {"center", v3(sp.center)}, {"radius", sp.radius},
              {"color", v3(sp.color)}, {"reflectance", sp.reflectance}};
    if (s.shading == Shading::kPhong) {
      j["diffuse"] = sp.diffuse;
      j["specular"] = sp.specular;
      j["shininess"] = sp.shininess;
    }
    spheres.push_back(j);
  }
  root["spheres"] = spheres;
  return root.dump(2) + "\n";
}

}  // namespace catoptric
