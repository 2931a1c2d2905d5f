// Colour fields for phong shading: a mesh of Coons patches over a patch's curvilinear
// trapezoids whose corner colours are exact samples, subdivided until bilinear interpolation
// is within a colour tolerance at every check point (the centre and the four edge midpoints
// of each piece).
//
// Each trapezoid is cut into columns at the joints of its bottom and top chains, so a column
// is bounded below and above by one cubic each. A piece is the ruled surface between a bottom
// and a top cubic, (1 - v) B(u) + v T(u), which is exactly the Coons patch with those edges and
// straight sides; it splits in u by de Casteljau on both cubics and in v at the average cubic
// (B + T) / 2. So the pieces tile the trapezoid exactly, neighbours share their edges, and the
// mesh follows the curved boundary with few patches.
#pragma once

#include <functional>
#include <vector>

#include "forest/forest.hpp"
#include "scene/scene.hpp"

namespace catoptric {

// The colour at an image point; false where it cannot be evaluated (outside the chain).
using ColourSample = std::function<bool(Vec2, Rgb&)>;

struct MeshOptions {
  double colour_tol = 1.0 / 255;  // per channel: one grey level
  double min_size = 0;             // pieces smaller than this (image-plane units) stop splitting
  int max_depth = 8;               // subdivisions per column and direction
};

void colour_mesh(const std::vector<forest::Trapezoid>& traps, const ColourSample& colour,
                 const MeshOptions& options, std::vector<forest::CoonsPatch>& out);

}  // namespace catoptric
