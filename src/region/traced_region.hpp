// The region of one reflection, from the certified cell search's evidence
// (region/child_search.hpp): its outline traced as a level set of the extended chain's gap
// (contour/level_set_tracer.hpp), within a window, as polygon loops on the region grid.
//
// Every change of sign the search found starts a walk (unless a traced loop already passes
// there), and every sample whose membership is known exactly is then checked against the
// traced loops: an inside sample outside them, or an outside sample inside them, means a
// component or a hole the walks missed, and it is traced from the nearest change of sign along
// a line through the sample. So the region holds every sample point the search classified.
//
// Where a walk cannot go on (a corner or cusp of the outline it cannot resolve), the tracer
// follows that loop on a lattice instead (contour/grid_walk.hpp); where the loops still
// disagree with the samples, the whole region is traced again on the lattice alone. What is
// left in `problems` is a region nothing could certify: the build fails on it
// (docs/region-culling.md, "What is not certified").
#pragma once

#include <string>
#include <vector>

#include "contour/extended_chain.hpp"
#include "contour/level_set_tracer.hpp"
#include "region/child_search.hpp"
#include "region/region.hpp"

namespace catoptric {

struct TracedRegion {
  Region region;
  std::vector<std::string> problems;  // walks that did not close, samples left unreconciled
  size_t lattice_loops = 0;           // loops followed on the lattice
  bool retraced_on_lattice = false;   // the whole region traced again on the lattice
};

// How far the traced polygon's chords may lie from the outline, in units of the geometric
// tolerance (the forest's shared chains bow them back out by up to as much,
// methods/ctm/forest_convert.cpp). With the chains fitted within 0.05 tol, chords within tol / 4
// left 0.25% of the pixels of PyMOL's il2.pdb, drawn flat at depth 0 at its import size, more
// than 4/255 off `rt --spp 16`, and chords within tol / 16 0.14% (docs/ctm.md, "Edges of small
// balls").
inline constexpr double kTracedChordTols = 1.0 / 8;

// `tol` is the geometric tolerance (chords within kTracedChordTols * tol of the outline, the
// lattice's spacing tol / 4). `lattice_cells`: LevelSetOptions::lattice_cells (0: no lattice
// fallback).
TracedRegion trace_region(const ExtendedChain& chain, const CandidateEvidence& evidence,
                          const Box2& window, const Grid& grid, double tol,
                          size_t lattice_cells = kDefaultLatticeCells);

// The regions R(S) of every sphere S (level 0) within the window, in sphere index order, each
// clipped to the window: the same search and tracer over the eye rays, the outlines traced on
// up to `threads` threads (the same regions for any count).
// Throws UncertifiedError when the region has problems left.
std::vector<Region> base_regions(const Scene& scene, const Camera& camera, const Box2& window,
                                 const Grid& grid, double tol,
                                 size_t lattice_cells = kDefaultLatticeCells, int threads = 1);

// Throws UncertifiedError, naming the reflection (`string`) and the first problem, when the
// traced region has problems left.
void require_certified(const TracedRegion& region, const std::string& string);

}  // namespace catoptric
