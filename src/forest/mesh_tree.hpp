// A compact, exact form of a phong colour mesh: the subdivision tree of ruled pieces over a
// patch's trapezoid columns, plus the colours at the tree's vertices. The CTM builds it
// (src/methods/ctm/colour_mesh.cpp), the file stores it (docs/forest-format.md), and both expand it
// with expand_mesh_tree() into the Coons patches drivers draw, so geometry is never stored:
// it follows from the patch's trapezoids.
//
// Columns: each trapezoid, left to right, cut at the joints of its bottom and top cubics, so
// a column is the ruled surface (1 - v) B(u) + v T(u) between one bottom and one top cubic.
// Codes, one per tree node in preorder over the columns in order: 0 = leaf, 1 = split in u
// (both cubics by de Casteljau at 1/2), 2 = split in v (at the average cubic (B + T) / 2).
// Vertices: every leaf corner, identified by (column, u, v) in the column's parameters, each
// listed once, in the order leaves first meet them (preorder, corners B(0) B(1) T(1) T(0)).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "forest/forest.hpp"

namespace catoptric::forest {

struct MeshPiece {
  Bezier bottom, top;  // both left to right
};

inline constexpr int kMaxMeshTreeDepth = 24;  // splits per direction a reader accepts

std::vector<MeshPiece> mesh_columns(const std::vector<Trapezoid>& traps);
void split_piece_u(const MeshPiece& p, MeshPiece& left, MeshPiece& right);
void split_piece_v(const MeshPiece& p, MeshPiece& lower, MeshPiece& upper);

// The Coons patch of a piece with its four corner colours (B(0), B(1), T(1), T(0)).
CoonsPatch piece_patch(const MeshPiece& p, const Colour corners[4]);

// Expands a tree. False (with `error` set) if the codes do not form exactly one tree per
// column, nest deeper than kMaxMeshTreeDepth, need more than `max_leaves` leaves, or the
// vertex colours are not exactly one per distinct leaf corner.
bool expand_mesh_tree(const std::vector<MeshPiece>& columns, const std::vector<uint8_t>& codes,
                      const std::vector<Colour>& vertex_colours, size_t max_leaves,
                      std::vector<CoonsPatch>& out, std::string* error);

// The patch's Coons mesh: its own, or, for a compact field (ColourField::compact), expanded from
// its tree into `scratch` (the tree was checked when the patch was read).
const std::vector<CoonsPatch>& patch_mesh(const Patch& patch, std::vector<CoonsPatch>& scratch);

}  // namespace catoptric::forest
