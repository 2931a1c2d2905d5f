#include "scene/pov_export.hpp"

#include <cstdio>
#include <sstream>

#include "scene/camera.hpp"

namespace catoptric {
namespace {

// 17 significant digits: the double POV-Ray reads back is the one written.
std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string vec(const Vec3& v) {
  return "<" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + ">";
}

}  // namespace

std::string pov_scene_text(const Scene& scene, int max_depth) {
  const int depth = max_depth >= 0 ? max_depth : scene.max_depth;
  const Camera cam(scene);
  std::ostringstream o;
  o << "// Written by `catoptric export-pov` (src/scene/pov_export.cpp) from a catoptric-scene/1\n"
       "// scene: the spec's camera and "
    << (scene.shading == Shading::kPhong ? "phong" : "flat") << " shading, " << depth
    << " levels of reflection.\n"
       "#version 3.7;\n\n"
       // Linear colours (no gamma curve, as the spec); primary ray = trace level 1, so d mirror
       // levels need d + 1; no adaptive depth cut-off; ambient taken as given.
       "global_settings {\n"
       "  assumed_gamma 1.0\n"
       "  max_trace_level "
    << depth + 1
    << "\n"
       "  adc_bailout 0\n"
       "  ambient_light rgb <1, 1, 1>\n"
       "}\n\n"
    << "background { color rgb " << vec(scene.background) << " }\n\n";
  // POV-Ray's ray through pixel (i, j) of W x H is direction + x0 right + y0 up with
  // x0 = (i + 0.5) / W - 0.5 and y0 = 0.5 - (j + 0.5) / H, so right = 2 w r and up = 2 h u
  // give the spec's f + x r + y u at its pixel centres. Explicit vectors (no look_at, no
  // angle) are used by POV-Ray as written, whatever the handedness.
  const Vec3 right = (2 * cam.half_width()) * cam.right();
  const Vec3 up = (2 * cam.half_height()) * cam.up();
  o << "camera {\n  "
    << (cam.projection() == Projection::kPerspective ? "perspective" : "orthographic") << "\n"
    << "  location " << vec(cam.eye()) << "\n"
    << "  direction " << vec(cam.forward()) << "\n"
    << "  right " << vec(right) << "\n"
    << "  up " << vec(up) << "\n"
    << "}\n\n";
  const bool phong = scene.shading == Shading::kPhong;
  if (phong) {
    // Directional light from `direction` with no fading. No shadows (spec, version 1): the
    // spheres are `no_shadow`; a `shadowless` light would also lose its Phong highlights.
    for (const Light& l : scene.lights) {
      o << "light_source {\n  " << vec(1e6 * l.direction) << "\n  color rgb " << vec(l.color)
        << "\n  parallel\n  point_at <0, 0, 0>\n}\n\n";
    }
  }
  for (const Sphere& s : scene.spheres) {
    o << "// " << s.name << "\nsphere {\n  " << vec(s.center) << ", " << num(s.radius) << "\n"
      << "  no_shadow\n  texture {\n    pigment { color rgb " << vec(s.color)
      << " }\n    finish {\n";
    if (phong) {
      o << "      ambient " << num(scene.ambient) << "\n      diffuse " << num(s.diffuse)
        << "\n      brilliance 1\n      phong " << num(s.specular) << "\n      phong_size "
        << num(s.shininess) << "\n";
    } else {
      o << "      ambient 1\n      diffuse 0\n      phong 0\n";
    }
    o << "      specular 0\n      reflection { " << num(s.reflectance) << " }\n"
      << "    }\n  }\n}\n\n";
  }
  return o.str();
}

std::string PovAntialias::label() const {
  if (method == 0) return "none";
  std::string s = "AM" + std::to_string(method) + " R" + std::to_string(depth);
  return threshold > 0 ? s + " A" + num(threshold) : s;
}

std::vector<std::string> pov_render_args(const std::string& pov_file, const std::string& png_out,
                                         int width, int height, const PovAntialias& aa,
                                         int threads) {
  std::vector<std::string> a = {"+I" + pov_file,
                                "+O" + png_out,
                                "+W" + std::to_string(width),
                                "+H" + std::to_string(height),
                                "+FN16",  // 16-bit PNG
                                "-UA",    // no alpha channel: the background is a colour
                                "-D",     // no display window
                                "-P",     // no pause
                                "-V",     // no verbose progress
                                "File_Gamma=1.0",
                                "Dither=off",
                                "+WT" + std::to_string(threads > 0 ? threads : 1)};
  if (aa.method == 0) {
    a.push_back("-A");
  } else {
    char t[32];  // "+A0" alone is refused: POV-Ray wants the threshold with a decimal point
    std::snprintf(t, sizeof t, "+A%.6f", aa.threshold);
    a.push_back(t);
    a.push_back("+AM" + std::to_string(aa.method));
    a.push_back("+R" + std::to_string(aa.depth));
    a.push_back("-J");  // no jitter: deterministic
  }
  return a;
}

}  // namespace catoptric
