// Colour fields for phong shading: a mesh of Coons patches over a patch's trapezoids whose
// corner colours are exact samples, subdivided until bilinear interpolation is within a colour
// tolerance at every check point (the centre and the four edge midpoints of each piece).
//
// Each trapezoid is cut at every vertex of its bottom and top polylines, so every piece is a
// quad with straight top and bottom and vertical sides: the mesh covers the region exactly.
#pragma once

#include <functional>
#include <vector>

#include "ctm/trapezoid_decompose.hpp"
#include "forest/forest.hpp"
#include "scene/scene.hpp"

namespace catoptric {

// The colour at an image point; false where it cannot be evaluated (outside the chain).
using ColourSample = std::function<bool(Vec2, Rgb&)>;

struct MeshOptions {
  double colour_tol = 0.25 / 255;  // per channel
  double min_size = 0;             // pieces smaller than this (image-plane units) stop splitting
  int max_depth = 8;               // subdivisions per column and direction
};

void colour_mesh(const std::vector<PolyTrapezoid>& traps, const ColourSample& colour, const MeshOptions& options,
                 std::vector<forest::CoonsPatch>& out);

}  // namespace catoptric
