// The curvilinear trapezoid method (the thesis's chapter 8): from a scene, the tree of visible
// reflection regions and the planar subdivision of the image into deepest-visible cells.
//
// - Base spheres are taken front to back by the power of the eye, |c - e|^2 - r^2 (exact for
//   disjoint spheres; orthographic: depth of the centre along the view direction).
// - Each node's children are the reflections of the other spheres in its sphere S0. A child's
//   visible region is its reflection region, inside the parent's visible region, minus the
//   regions of siblings in front of it. Which of two siblings is in front is constant on each
//   connected piece of their overlap (the radical-plane argument of geometry-notes section 2),
//   so it is decided exactly by tracing one point of each piece.
// - A child is not built when its visible area is below the output pixel (4 x tol on a side)
//   or when its largest possible contribution is under half a grey level (CtmOptions).
// - Where the cell search leaves a leaf open (a reflection may hide there in a sliver thinner
//   than its samples), the leaf is sampled and, if what it holds changes its pixel by 1/255 or
//   more and the pixel budget has no room for it, its part of the node's cell becomes a limb
//   estimate: a flat child in the measured colour (limb_estimates.hpp, docs/ctm.md).
#pragma once

#include <string>
#include <vector>

#include "methods/shared/mirror_sampler.hpp"
#include "methods/shared/limb_estimates.hpp"
#include "region/prune_budget.hpp"
#include "region/region.hpp"
#include "region/traced_region.hpp"
#include "scene/scene.hpp"

namespace catoptric {

struct CtmOptions {
  double tol = 0;           // geometric tolerance, image-plane units; 0: a quarter pixel of the
                            // scene's image size (of 256 rows if it is smaller: quarter_pixel_tol)
  // The output pixel's width and height, image-plane units, on the grid from the image's lower
  // left corner: what the pruning, the cell search's leaves, the limb estimates and the prune
  // budget count in. 0: a 4 tol square (the pixel the tolerance is a quarter of). Larger when
  // the geometry is traced finer than the output's pixel (a picture drawn smaller than its
  // scene); not square at a size not of the scene's aspect.
  Vec2 pixel{0, 0};
  int max_depth = -1;       // -1: the scene's
  double min_area_px = 1.0; // prune visible regions smaller than this many output pixels
  double min_contribution = 0.5 / 255;  // prune subtrees that cannot change a channel by more
  // A visible region under min_area_px is left out only while no output pixel collects more
  // than this from left-out regions (region/prune_budget.hpp); otherwise it is built.
  double prune_budget = kDefaultPruneBudget;
  int threads = 0;          // 0: all cores; the result does not depend on it
  bool progress = false;
  // Limb estimates for the leaves the cell search leaves open (methods/shared/limb_estimates.hpp); 0: none.
  int estimate_samples = kEstimateSamples;
  // Their leaves sampled again while a doubling moves the pixel by more than this
  // (LimbEstimateOptions::settled_change; negative: only while the spacing is above 2 tol).
  double estimate_settled_change = kSettledChange;
  // Leaves the cell's outline crosses sampled again beside this many that were
  // (LimbEstimateOptions::beside_refined; 0: never).
  int estimate_beside_refined = kBesideRefined;
  // A reflection whose visible region is under this many output pixels (and that could have
  // reflections of its own) is not searched for them: its region is sampled instead, as the
  // limb estimates sample an open leaf (methods/shared/limb_estimates.hpp), one output pixel at a time. 0:
  // every node is searched. Needs estimate_samples > 0.
  double sample_below_px = kSampleBelowPixels;
  // A reflection the cell search sees in at most this many of its leaves (output pixels) and
  // in no larger cell is not traced: those leaves join the open ones, which the limb estimates
  // sample for their mean (region/reflection_children.hpp). 0: every reflection seen is
  // traced. Needs estimate_samples > 0.
  size_t measure_below_px = kMeasureBelowPixels;
  // Cells a loop may take on the tracer's lattice, where its smooth walk cannot go on
  // (contour/grid_walk.hpp); 0: no lattice. A region that still cannot be traced stops the
  // build with UncertifiedError.
  size_t lattice_cells = kDefaultLatticeCells;
};

struct CtmNode {
  std::vector<int> string;  // S0 first, the directly seen sphere last
  int parent = -1;
  int level = 0;
  double weight = 1;        // product of the mirrors' reflectances (S1 .. Sn)
  Rgb own{0.0};             // flat: weight * C(S0)
  Rgb chain_sum{0.0};       // sum of own over the node and its ancestors
  Rgb escape{0.0};          // weight * K(S0) * background where S0's mirror ray escapes
  Region visible;
  std::vector<int> children;
  // A limb estimate (methods/shared/limb_estimates.hpp): a piece of the parent's cell in one
  // sampled colour, not a reflection. Its string is the parent's with S0 repeated ("AA": a
  // sphere cannot reflect itself, so no reflection has that string); it has no children.
  bool estimate = false;
  Rgb estimate_total{0.0};   // the colour it shows
  Rgb estimate_change{0.0};  // that minus what the parent's cell showed there (the additive view)
};

struct CtmLevelStats {
  size_t possible = 0;      // n (n-1)^level
  size_t culled = 0;        // candidates ruled out by the certified bounds, never traced
  size_t candidates = 0;    // children whose region was traced
  size_t cells = 0;         // cells of the certified search
  size_t unresolved = 0;    // search leaves where a candidate may hide in a sliver
  size_t built = 0;
  size_t empty = 0;         // reflection region empty or entirely hidden
  size_t measured = 0;      // seen in too few leaves to trace: left to the limb estimates
  size_t pruned_area = 0;
  size_t pruned_contribution = 0;
  size_t estimated = 0;     // limb estimates (leaves of the level above, sampled)
  size_t lattice = 0;       // regions with loops followed on the tracer's lattice
  size_t sampled = 0;       // nodes of the level above whose regions were sampled, not searched
};

struct CtmResult {
  double tol = 0;
  int max_depth = 0;
  Grid grid{1.0};
  std::vector<CtmNode> nodes;        // base spheres first, in front-to-back order
  std::vector<Region> cells;         // cells[i]: node i's visible region minus its children's
  std::vector<Rgb> cell_colour;      // full colour seen in cells[i] (flat shading)
  std::vector<CtmLevelStats> levels; // index: level
  double seconds = 0;
  double trace_seconds = 0;  // searching for and tracing reflection contours, summed over the threads
};

CtmResult ctm_build(const Scene& scene, const CtmOptions& options);

// The options for a forest drawn at width x height pixels: tol, unless set, the region methods'
// default for that size (default_region_tol: a quarter of the finer of its pixel and the
// scene's), and `pixel` its pixel (at least 4 tol).
void fit_to_output(CtmOptions& options, const Scene& scene, int width, int height);

}  // namespace catoptric
