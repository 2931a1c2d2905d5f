#include "scene/scene.hpp"

namespace catoptric {

int Scene::find_sphere(const std::string& name) const {
  for (size_t i = 0; i < spheres.size(); ++i)
    if (spheres[i].name == name) return int(i);
  return -1;
}

Scene scaled_scene(const Scene& scene, double s) {
  Scene out = scene;
  out.camera.eye *= s;
  out.camera.look_at *= s;
  out.camera.height *= s;
  for (Sphere& sp : out.spheres) {
    sp.center *= s;
    sp.radius *= s;
  }
  return out;
}

}  // namespace catoptric
