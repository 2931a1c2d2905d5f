// A catoptric-scene/1 scene as a POV-Ray 3.7 scene file that renders the spec's picture: the
// same camera rays through the same pixel centres, and the spec's shading model (flat:
// C + K * reflected; phong: ambient + diffuse + Phong highlight under shadowless directional
// lights) with POV-Ray's defaults that would change it switched off. docs/bench/README.md
// ("POV-Ray") says how each setting was checked; tests/pov/pov_export_test.cpp renders through
// POV-Ray and compares with the reference ray tracer.
#pragma once

#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace catoptric {

// The scene as POV-Ray scene description text. max_depth -1: the scene's.
std::string pov_scene_text(const Scene& scene, int max_depth = -1);

// POV-Ray's anti-aliasing for a render.
struct PovAntialias {
  int method = 0;  // 0: none (one ray through each pixel centre), 1 or 2: +AM1 / +AM2
  int depth = 3;   // +R: method 1 traces a depth x depth grid, method 2 subdivides depth times
  double threshold = 0.0;     // +A: 0 supersamples every pixel
  std::string label() const;  // "none", "AM1 R3 A0", ...
};

// Command-line arguments (without the program name) for `povray` rendering `pov_file` to a
// 16-bit linear PNG without alpha, dithering, display or jitter, on `threads` threads.
std::vector<std::string> pov_render_args(const std::string& pov_file, const std::string& png_out,
                                         int width, int height, const PovAntialias& aa,
                                         int threads);

}  // namespace catoptric
