// The fallback of the level-set tracer (level_set_tracer.hpp): follows the boundary of
// { f < 0 } through the cells of a square lattice, by the signs of f at the lattice's nodes
// (marching squares, one loop at a time), with each vertex the zero of f on a cell edge found
// by bisection.
//
// It needs no gradient and no smoothness: a corner or cusp of the zero set (where a reflection's
// outline runs into its mirror's limb) is only a cell whose signs say which edges the boundary
// crosses. What it cannot see is a piece of the region, or a notch of it, that lies between the
// nodes, narrower than the spacing: such a piece is found only when a finer spacing is tried.
//
// The loop has the region on its left (counter-clockwise round the region, clockwise round a
// hole), as the tracer's. Its vertices lie on the zero set within `point_tol`; between two
// vertices (at most one cell diagonal apart) the boundary is the cell's, so where it is smooth
// with radius r the chord is within spacing^2 / (4 r) of it, and at a corner within one spacing.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/vec.hpp"

namespace catoptric {

struct GridWalkOptions {
  double spacing = 0;     // the lattice's cell side
  Vec2 origin{0, 0};      // a node of the lattice
  double point_tol = 0;   // bisection on an edge stops below this
  size_t max_cells = 0;   // cells a loop may pass through before the walk gives up
};

// The loop through the cell (or a neighbour of it) that holds `start`, a point of the zero set.
// False, with the reason in `why`, when no cell within one spacing of `start` has nodes of both
// signs (the region is thinner there than the spacing) or the loop passes through more than
// max_cells cells.
bool grid_walk(const std::function<double(Vec2)>& f, Vec2 start, const GridWalkOptions& options,
               std::vector<Vec2>& loop, std::string& why);

// The same from a lattice with a node at `anchor` (a point whose side is known, the sample a
// start was found from), ignoring options.origin: the first change of sign on a lattice line
// from the anchor (the one towards `start` first) starts the loop, so a region thinner than the
// spacing still gives a loop wherever the anchor lies in it. False when none of the four lines
// changes sign within eight times start's distance (and 16 cells) of the anchor.
bool grid_walk_from_anchor(const std::function<double(Vec2)>& f, Vec2 anchor, Vec2 start,
                           const GridWalkOptions& options, std::vector<Vec2>& loop, std::string& why);

}  // namespace catoptric
