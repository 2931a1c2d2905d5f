// Colour fields for phong shading: a mesh of Coons patches over a patch's curvilinear
// trapezoids whose corner colours are exact samples, subdivided until bilinear interpolation
// is within a colour tolerance at every check point (the centre and the four edge midpoints
// of each piece).
//
// The pieces are those of src/forest/mesh_tree.hpp: columns of the trapezoids between one
// bottom and one top cubic, split in u by de Casteljau and in v at the average cubic, each
// exactly the Coons patch with straight sides. So the pieces tile the trapezoid exactly,
// follow the curved boundary, and the mesh is stored as its split tree plus vertex colours.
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
  double min_size = 0;            // pieces smaller than this (image-plane units) stop splitting
  int max_depth = 8;              // subdivisions per column and direction
};

// Fills field.tree, field.tree_colours and, if `expand`, field.mesh (the tree expanded, as a
// reader of the file expands it: forest/mesh_tree.hpp).
void colour_mesh(const std::vector<forest::Trapezoid>& traps, const ColourSample& colour,
                 const MeshOptions& options, forest::ColourField& field, bool expand = true);

}  // namespace catoptric
