// Phong colour fields for drivers without smooth shading (SVG, libharu): a Coons patch is cut
// along its parameter lines into small pieces, each filled with one flat colour.
//
// The isoparametric lines of a Coons patch with cubic edges are themselves cubics, so every
// piece is bounded exactly by four cubic Beziers (no geometric error), and neighbouring pieces
// share their boundary curves. Colour: the field is bilinear in (u, v) over the patch (PDF
// shading type 6); a piece is flat-filled with the midrange of its corner colours, and pieces
// are split until that is within `tolerance` of the field everywhere in the piece, per channel.
#pragma once

#include <vector>

#include "forest/forest.hpp"

namespace catoptric::drivers {

struct FlatPiece {
  forest::Bezier edges[4];  // a closed loop: edges[k].p[3] == edges[(k + 1) % 4].p[0]
  forest::Colour colour;
};

// Default per-channel colour tolerance of the flat pieces: one 8-bit grey level.
inline constexpr double kPieceColourTolerance = 1.0 / 255.0;

// Point of the patch at parameters (u, v): u runs along edges[0], v from edges[0] to edges[2].
forest::Point coons_point(const forest::CoonsPatch& patch, double u, double v);
forest::Colour coons_colour(const forest::CoonsPatch& patch, double u, double v);

// Appends the pieces of `patch` to `out`. A piece whose control points span less than
// `min_size` (image-plane units; drivers pass one device unit) in x and y is not split further:
// there the colour error is at most the field's change over min_size instead of `tolerance`.
// max_depth bounds the number of halvings in each direction (at most 4^max_depth pieces).
void coons_flat_pieces(const forest::CoonsPatch& patch, double tolerance,
                       std::vector<FlatPiece>& out, double min_size = 0, int max_depth = 10);

// The tolerance drivers use: kPieceColourTolerance, or the forest's own colour tolerance when
// that is coarser (splitting finer than the mesh's own accuracy buys nothing).
double piece_tolerance(const forest::Forest& forest);

}  // namespace catoptric::drivers
