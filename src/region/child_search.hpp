// Which reflections a node can show, decided before any contour is traced: one certified
// quadtree per node, shared by all its candidate children (docs/region-culling.md).
//
// For a node with chain S0 .. Sn and a box around its visible region, each cell gets the
// interval enclosure of its mirror-ray bundle (contour/chain_bounds.hpp), and each candidate X
// still possible in the cell gets an interval of gap_X over it:
//   - the cell's cone (ChainBounds::cone) misses X, or gap_X > 0 on the whole cell: X is not
//     seen there (culled, with no tracing; the cone test is the cheap one, tried first);
//   - the chain exists on the whole cell and gap_X < 0: X covers the cell;
//   - otherwise the cell is split, down to `leaf`, and a leaf is sampled at its centre and
//     corners with the exact (extended) chain. A change of sign between two samples gives a
//     starting point for the tracer; a sample with gap_X < 0 where the chain exists is a point
//     of X's region, found by exact membership. A leaf where X may be present but no sample
//     shows it is kept as unresolved: X's region there, if any, is thinner than the samples.
//     Unresolved leaves are counted in the build's level table; they are not yet certified
//     (docs/region-culling.md, "What is not certified"). A crowded cell two leaves across (more
//     than kCrowdedCandidates candidates open) has its leaves sampled without bounds of their
//     own (docs/region-culling.md, "Crowded cells").
// A candidate with no evidence at all is certainly absent from the box.
#pragma once

#include <utility>
#include <vector>

#include "contour/chain_bounds.hpp"
#include "contour/extended_chain.hpp"
#include "region/region_mask.hpp"
#include "scene/sphere_bvh.hpp"

namespace catoptric {

struct CandidateEvidence {
  int sphere = -1;
  std::vector<std::pair<Vec2, Vec2>> crossings;  // (gap < 0, gap >= 0) sample pairs
  std::vector<Vec2> inside;                      // samples in the region (the chain exists)
  std::vector<Vec2> outside;                     // samples out of it where the chain exists
  size_t unresolved = 0;                         // leaves that may hold a sliver of the region
  bool covers_a_cell = false;
  // The leaves whose samples show the region (a crossing or a sample inside), once each, and
  // whether any cell larger than a leaf does (a covered cell, or a strip's corners): with the
  // unresolved leaves, where the region can be at all.
  std::vector<Box2> seen_leaves;
  bool seen_beyond_leaves = false;
  bool present() const { return !inside.empty(); }
};

struct ChildSearch {
  std::vector<CandidateEvidence> candidates;  // those not certainly absent, in input order
  size_t cells = 0;                           // quadtree cells evaluated
  size_t leaves = 0;
  size_t crowded_cells = 0;  // cells whose leaves were sampled without bounds (see below)
  size_t cone_crowded_cells = 0;  // of which crowded by the cone test alone (kConeCrowded)
  std::vector<Box2> open_leaves;  // the leaves where some candidate is unresolved, once each
  // The spheres unresolved in open leaf i: open_spheres[open_begin[i] .. open_begin[i + 1]),
  // or, where more than kListedOpen are (a limb leaf whose rays fan over a whole molecule),
  // only their number, open_unlisted[i] (0 where they are listed). Listing them all wrote 295
  // million entries (1.2 GB) on the way through PyMOL's 1hpv.pdb at depth 1.
  std::vector<int> open_spheres;
  std::vector<size_t> open_begin{0};
  std::vector<size_t> open_unlisted;
};

// The most unresolved spheres an open leaf lists (ChildSearch::open_unlisted).
inline constexpr size_t kListedOpen = 16;

// A cell at most two leaves across in which more than this many candidates are still open has
// its leaves sampled directly, without bounds of their own (docs/region-culling.md, "Crowded
// cells").
inline constexpr size_t kCrowdedCandidates = 2;
// Such a cell in which more than this many candidates pass the cone test is sampled so without
// its gap bounds being computed at all (or more than `crowded`, if that is larger).
inline constexpr size_t kConeCrowded = 16;
// And a cell of up to this many leaves across in which they do is split for them, without gap
// bounds, down to the two-leaf cells that are then crowded.
inline constexpr double kConeSplitLeaves = 16;

// `candidates` are sphere indices; `box` bounds the node's visible region; `leaf` is the cell
// size at which sampling starts (the output pixel: its width and height, which differ a little
// when a picture is drawn at a size not of the scene's aspect).
// `within`, if given, limits the search to cells that may meet it (the parent's visible region).
// `crowded`: the crowded-cell threshold (SIZE_MAX: bounds down to every leaf).
// `spheres`, if given (the scene's spheres), finds which candidates a leaf's sample rays may hit
// where many are open, instead of testing each: the same evidence, bit for bit.
// `root`, if positive, is the size of the root cells that tile `box` exactly (the same power
// of two times `leaf` on both axes, so that every leaf is a `leaf` rectangle:
// aligned_search_box); otherwise the box is cut into about four square cells across.
ChildSearch search_children(const ChainBounds& bounds, const ExtendedChain& chain, const Box2& box,
                            const std::vector<int>& candidates, Vec2 leaf,
                            const RegionMask* within = nullptr, size_t crowded = kCrowdedCandidates,
                            const SphereBvh* spheres = nullptr, Vec2 root = {0, 0});

// The box that a search aligned to a grid of `leaf` rectangles with a corner at `origin`
// covers for `box`: root cells of a power of two leaves (about four across the box's larger
// side), on that grid. Its leaves are then the grid's rectangles (the output pixels, when the
// grid is the image's), so what is sampled per leaf is the pixel's own mean.
struct AlignedBox {
  Box2 box;
  Vec2 root{0, 0};
};
AlignedBox aligned_search_box(const Box2& box, Vec2 origin, Vec2 leaf);

}  // namespace catoptric
