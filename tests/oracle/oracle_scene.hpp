// The independent oracle's own scene: the fields of shared/spec/scene-format.md as plain data,
// read from the JSON with nlohmann-json (a third-party parser) by code written from the spec
// alone. Nothing here uses src/: the oracle must agree with the engine, not share its code.
// (It does use glm, the third-party vector library, for 3-vectors.)
#pragma once

#include <glm/vec3.hpp>
#include <string>
#include <vector>

namespace catoptric {
struct Scene;
}

namespace catoptric::oracle {

using V3 = glm::dvec3;

struct OCamera {
  bool orthographic = false;
  V3 eye{0, 0, 0}, look_at{0, 0, 0}, up{0, 1, 0};
  double fov_deg = 40;  // perspective: full vertical field of view
  double height = 0;    // orthographic: world-space image height
};

struct OLight {
  V3 direction{0, 0, 1};  // towards the light, as written (the tracer normalises it)
  V3 color{1, 1, 1};
};

struct OSphere {
  std::string name;
  V3 center{0, 0, 0};
  double radius = 1;
  V3 color{0, 0, 0};
  double reflectance = 0;
  double diffuse = 1, specular = 0, shininess = 32;
};

struct OScene {
  OCamera camera;
  int width = 512, height = 512;
  V3 background{0, 0, 0};
  int max_depth = 3;
  bool phong = false;
  double ambient = 0.1;
  std::vector<OLight> lights;
  std::vector<OSphere> spheres;
};

// Reads a catoptric-scene/1 document with the spec's defaults. It trusts the input to be valid
// (validation is the engine's job, tested elsewhere); it throws only on a missing field.
OScene parse_scene_json(const std::string& text);
OScene load_scene_json(const std::string& path);

// The scene as a catoptric-scene/1 document, every field explicit (doubles written so that they
// read back exactly), so the engine can load exactly what the oracle traces.
std::string scene_json(const OScene& scene);

// A plain field-by-field copy of a scene the engine holds (for tests whose scenes are built in
// code, such as the contour suites): data only, no engine computation is involved.
OScene from_engine(const Scene& scene);

}  // namespace catoptric::oracle
