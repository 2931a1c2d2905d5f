// Estimates for the leaves the certified cell search leaves open (region/child_search.hpp).
//
// Where a mirror's limb reflects many spheres in bands thinner than the search's samples, a
// leaf (one output pixel) may hold reflections that no sample showed: the node's cell there
// shows only its mirror's escape colour, and the picture is too dark along every limb (on 3AL1
// at depth 1, 98% of the pixels more than 4/255 off the ray tracer were darker). Such a leaf
// gets, instead of nothing, its area mean: the leaf is sampled on an N x N grid, and each
// sample in the node's cell (its polygon) follows the node's chain to its mirror S0 and then
// the ray tracer (methods/shared/mirror_sampler.hpp) with the levels left. The samples whose chain
// exists and whose mirror ray does not go on to a built child give the mean colour there. (The
// cell is the node's visible region, so no other sphere hides the chain in it: the ray tracer
// is not asked again for the part of the path the node already knows.) Where that mean differs from what the
// cell shows by at least `min_change` in a channel, the leaf's part of the cell becomes an
// estimate: a piece of the node's cell with that constant colour (docs/ctm.md, "Limb
// estimates"). It is a measurement at the build's output pixel, not a certified region: the
// forest marks it (forest-format.md, estimate nodes) and `catoptric build` counts them.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "contour/reflection_field.hpp"
#include "methods/shared/mirror_sampler.hpp"
#include "region/region.hpp"
#include "scene/camera.hpp"
#include "scene/scene.hpp"

namespace catoptric {

struct LimbEstimate {
  Region region;     // the leaf's part of the node's cell
  Rgb total{0.0};    // mean colour of the samples in the cell: what the piece shows
  Rgb change{0.0};   // total minus the mean of what the cell showed at the same samples
  // What the estimate changes its piece by, in its most changed channel (for the pixel budget).
  double largest_change() const { return std::max({std::abs(change.x), std::abs(change.y), std::abs(change.z)}); }
};

// The default N of N x N samples per open leaf, for every region method that makes estimates.
inline constexpr int kEstimateSamples = 4;
// The spread of a leaf's samples above which it is sampled again, twice as finely.
inline constexpr double kRefineSpread = 16.0 / 255;
// A leaf sampled again whose mean moved its pixel by more than this is sampled again
// (LimbEstimateOptions::settled_change). Three quarters of the bar's 4/255, since the pixel
// budget may spend 2/255 of it (region/prune_budget.hpp): at 6/255 PyMOL's 1tii.pdb (5 684
// atoms, 512 x 440) had 98.74% of its pixels within 4/255 of `rt --spp 16`, at 3/255 99.11%,
// for 22-30% more CPU on proteins (docs/ctm.md, "Limb estimates").
inline constexpr double kSettledChange = 3.0 / 255;
// The most samples per side a refined leaf takes.
inline constexpr int kMostRefinedSamples = 16;
// A leaf the cell's outline crosses with at least this many of its eight neighbours sampled
// again is sampled again itself (LimbEstimateOptions::beside_refined). PyMOL's il2.pdb imported
// flat, at 800 x 561: 98.90% of pixels within 4/255 of `rt --spp 16` without, 99.13% with 3,
// for 1-3% more build time on the molecule (docs/ctm.md, "Edges of small balls").
inline constexpr int kBesideRefined = 3;

struct LimbEstimateOptions {
  int samples = kEstimateSamples;       // N: N x N samples per leaf
  // An estimate that would change its leaf's pixel (the change times the share of the leaf's
  // samples in the cell) by less than this in every channel is not made.
  double min_change = 1.0 / 255;
  // A leaf whose samples' colours span more than this in a channel is sampled again at 2N x 2N
  // (docs/ctm.md, "Limb estimates"); 0: never.
  double refine_spread = kRefineSpread;
  // Where the samples still disagree, the leaf is sampled again, twice as finely each time,
  // while its sample spacing is above this (image-plane units), up to kMostRefinedSamples per side: a leaf much
  // larger than the geometry's tolerance (a picture drawn far smaller than its scene) holds
  // more detail than 2N x 2N samples average. 0: once.
  double min_spacing = 0;
  // And below it, while the last doubling moved the leaf's pixel (the mean's change times the
  // share of the samples in the cell) by more than this in a channel: the error left in the
  // mean is about what the doubling moved it by. Negative: never.
  double settled_change = kSettledChange;
  // A leaf the cell's outline crosses, not sampled again, with at least this many neighbours
  // that were (a sliver along the limb that passed between its samples) is sampled again from
  // 2N x 2N. 0: never.
  int beside_refined = kBesideRefined;
};

// What a node's cell shows at an image point without estimates: `own`, its chain's own colour,
// and `shown`, own plus the escape term.
struct CellShade {
  Rgb own{0.0}, shown{0.0};
};
// Where that comes from: the node's chain shaded at each sample (chain_colour; phong, or a
// caller without the sums), followed once with the sample's mirror ray; or `value` everywhere
// (a flat node's chain sums).
struct CellShading {
  bool constant = false;
  CellShade value;
  static CellShading from_chain() { return {}; }
  static CellShading flat(const CellShade& v) { return {true, v}; }
};

// The node to sample: its string (S0 first), level and mirror weight, and the spheres of its
// built children.
struct SampledNode {
  const std::vector<int>& string;
  int level = 0;
  double weight = 1;
  const std::vector<int>& children;
};

// `mirrors`: the scene's mirror sampler at the build's depth; `cell`: the node's visible region
// minus its children's; `leaves`: the open leaves of its search.
std::vector<LimbEstimate> limb_estimates(const MirrorSampler& mirrors, const SampledNode& node,
                                         const Region& cell, const std::vector<Box2>& leaves,
                                         const CellShading& shading,
                                         const LimbEstimateOptions& options = {});

}  // namespace catoptric
