// One set of boundary curves for a whole forest. Every patch boundary (additive nodes and
// subdivision cells) is a polygon on the CTM's integer grid, and neighbouring patches share
// their vertices exactly (the conversion welds them first where Clipper's cuts left a vertex on
// a neighbour's edge: loop_weld.hpp). This cuts the union of all those polygons into chains between
// break points, fits each chain once with cubic Beziers, and lets every patch refer to the
// chains it runs along. So the forest stores each curve once, neighbours share their cubics
// bit for bit (no seams, no slivers), and the curves are few: a chain of hundreds of polygon
// vertices becomes a handful of cubics.
//
// Break points: vertices where other than two polygon edges meet (junctions), x-extrema and
// ends of vertical edges (so each chain is x-monotone, as trapezoid sides need), and corners
// sharper than 30 degrees (so the G1 fit does not round them off). All are properties of a
// vertex and its neighbours, so every loop through a vertex agrees on them.
//
// Tolerance: each chain's cubics are within `fit_tol` of the curve its polygon shows (the
// fitter's measure, src/core/bezier_fit.hpp), then made x-monotone by clamping the inner
// control points' x between the ends' (a chain whose clamped fit drifts past 1.5 fit_tol keeps
// its polygon edges as straight cubics instead). A traced polygon has its vertices on the curve
// and its chords inside it, by up to `chord_sagitta`. Fitted to the chords, the cubics spent
// most of their number following them, and came out up to fit_tol + chord_sagitta from the
// curve. So each chord is bowed out by the sagitta of the circle through its vertex neighbours
// (chord_bows), where both ends' circles agree: on random arcs a third as many cubics, the worst
// point nearer the curve (tests/ctm/shared_chains_test.cpp). Where the bowed fit fails the
// x-monotone check (the curve's own x-extremum lies beyond the chain's end vertex), the chain's
// end chords are fitted straight, and failing that every chord.
// With `keep_area`, each cubic's arms are then scaled by one factor that leaves no signed area
// between it and that curve (keep_area in the .cpp): within the tolerance, the least-squares
// arms lay inside a convex arc all along, and a scene's outlines with them
// (tests/ctm/shared_chains_test.cpp, FittedArcsKeepTheirArea).
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "region/region.hpp"
#include "forest/forest.hpp"

namespace catoptric {

class SharedChains {
 public:
  // `chord_sagitta`: how far the polygons' chords may cut inside the curves they were traced
  // from (0: the polygons are the curves). `keep_area`: each cubic's arms scaled to leave no
  // signed area against its curve (above). The CTM asks it for flat forests alone: in a phong
  // forest an outline moved out onto the sphere's true limb, where the shading falls to its
  // edge as a square root, made the colour meshes along it a third larger (phong-pair's lean
  // forest 64.8 -> 84.8 KB, over its PNG), and there the limb's own darkness leaves the outline
  // little contrast to show its offset by.
  SharedChains(const Grid& grid, double fit_tol, double chord_sagitta = 0, bool keep_area = false);
  // Registers the loops of a patch. Call for every patch before build(). Returns each loop's
  // vertices, for loop_refs.
  std::vector<std::vector<int>> add_loops(const std::vector<Polygon>& loops);
  // Room for this many vertex registrations (loop vertices, repeats counted) without regrowing.
  void reserve(size_t registrations);
  // Splits the registered polygons into chains and fits them.
  // `threads` fit the chains (0: all cores); the chains do not depend on it.
  void build(int threads = 0);
  // The chains a registered loop runs along, in its order, from its vertices as add_loops
  // returned them.
  std::vector<forest::ChainRef> loop_refs(std::vector<int> vertices) const;
  const std::vector<std::vector<forest::Bezier>>& chains() const { return fitted_; }
  size_t vertex_count() const { return pos_.size(); }

 private:
  int vertex(const Vec2& p, uint64_t hash);
  void rehash(size_t slots);
  bool is_break(int v) const;
  std::vector<forest::Bezier> fit_chain(const std::vector<int>& verts) const;
  std::vector<double> chord_bows(const std::vector<Vec2>& pts) const;
  static uint64_t edge_key(int a, int b) { return uint64_t(uint32_t(a)) << 32 | uint32_t(b); }

  Grid grid_;
  double fit_tol_;
  double chord_sagitta_;
  bool keep_area_;
  std::vector<int> slots_;  // hashed fixed-point position -> vertex, -1 free (see .cpp)
  std::vector<uint64_t> hash_;  // each vertex's hash
  std::vector<Vec2> pos_;
  std::vector<std::vector<int>> nbr_;      // distinct neighbours
  struct EdgeChain {
    uint32_t chain;
    bool reversed;   // the edge runs against the chain's stored order
    uint32_t edges;  // edges in the chain
  };
  // A chain's first edge, (a, b) with a a break vertex, in both directions -> the chain.
  std::unordered_map<uint64_t, EdgeChain> edge_chain_;
  std::vector<std::vector<forest::Bezier>> fitted_;
};

}  // namespace catoptric
