// The bench's stability cases (docs/bench/README.md, section 3): the weak configurations of
// docs/stability.md as whole scenes, each method run on them against rt --spp 16.
#pragma once

#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace catoptric::bench {

struct StabilityScene {
  std::string name, what;
  Scene scene;
};

// `samples`: the folder of the sample scenes (one case is a sample).
std::vector<StabilityScene> stability_scenes(const std::string& samples);

}  // namespace catoptric::bench
