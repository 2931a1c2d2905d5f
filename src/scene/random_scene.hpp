// Random but valid scenes for tests and benchmarks: disjoint spheres in front of the camera,
// reproducible from a random seed.
#pragma once

#include <cstdint>

#include "scene/scene.hpp"

namespace catoptric {

struct RandomSceneOptions {
  int spheres = 5;
  int max_depth = 2;
  int width = 512, height = 512;
  double min_gap = 0.02;  // smallest gap between spheres, relative to the mean radius
  bool orthographic = false;
};

Scene random_scene(uint64_t random_seed, const RandomSceneOptions& options);

}  // namespace catoptric
