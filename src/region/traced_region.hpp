// The region of one reflection, from the certified cell search's evidence
// (region/child_search.hpp): its outline traced as a level set of the extended chain's gap
// (contour/level_set_tracer.hpp), within a window, as polygon loops on the region grid.
//
// Every change of sign the search found starts a walk (unless a traced loop already passes
// there), and every sample whose membership is known exactly is then checked against the
// traced loops: an inside sample outside them, or an outside sample inside them, means a
// component or a hole the walks missed, and it is traced from the nearest change of sign along
// a line through the sample. So the region holds every sample point the search classified.
#pragma once

#include <string>
#include <vector>

#include "contour/extended_chain.hpp"
#include "region/child_search.hpp"
#include "region/region.hpp"

namespace catoptric {

struct TracedRegion {
  Region region;
  std::vector<std::string> problems;  // walks that did not close, samples left unreconciled
};

// `tol` is the geometric tolerance (chords within tol / 4 of the outline).
TracedRegion trace_region(const ExtendedChain& chain, const CandidateEvidence& evidence,
                          const Box2& window, const Grid& grid, double tol);

// The regions R(S) of every sphere S (level 0) within the window, in sphere index order, each
// clipped to the window: the same search and tracer over the eye rays.
std::vector<Region> base_regions(const Scene& scene, const Camera& camera, const Box2& window,
                                 const Grid& grid, double tol, std::vector<std::string>* problems);

}  // namespace catoptric
