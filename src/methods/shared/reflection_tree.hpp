// The node walk shared by the painter's (mpa) and z-buffer (mzm) methods: every reflection of
// every base sphere down to max_depth, as polygon regions, computed once before any pixel is
// touched. The thesis recurses over reflections while it paints; here the recursion is split in
// two so that the contours (the expensive part) are traced once while the pixels are painted
// band by band (bounded memory at any raster size, bands on several threads).
//
// Regions come from the contour primitives (reflection_region for the base spheres,
// child_regions for the rest) with the CTM's pruning: a child whose largest possible
// contribution is under min_contribution is not traced, a child whose painted region is
// smaller than one output pixel is dropped (its area keeps the parent's escape colour, within
// the same bound).
#pragma once

#include <vector>

#include "contour/reflection_field.hpp"
#include "raster/pixel_render.hpp"
#include "region/region.hpp"
#include "scene/camera.hpp"
#include "scene/scene.hpp"

namespace catoptric {

struct TreeOptions {
  double tol = 0;  // image-plane units, > 0
  int max_depth = 0;
  // An output pixel's width and height (image-plane units), on the grid from the image's lower
  // left corner: a region under a pixel's area is pruned, and the search's leaves and the
  // budget's cells are pixels.
  Vec2 pixel{0, 0};
  double min_area() const { return pixel.x * pixel.y; }
  // The child search's leaves, if not the pixel: a method that samples finer than its pixel
  // searches at its sample spacing (mzm: 4 tol, a quarter of the spacing being its tolerance).
  Vec2 search_leaf{0, 0};
  double min_contribution = 0.5 / 255;
  // true: each node's painted region is its region minus the overlap pieces where a sibling
  // hides it (hidden_by_siblings, exact), so siblings are disjoint; the base spheres too (the
  // eye's children). false: the whole region, for methods that resolve siblings themselves
  // (painter's thesis order, z-buffer).
  bool exact_siblings = true;
  // A node whose painted region is under this area (image-plane units squared; 0: none) is not
  // searched for reflections: it is marked `sampled`, and the method samples what its mirror
  // reflects (mzm: the ray tracer along each sample's mirror ray).
  double sample_below_area = 0;
  // N > 0 (with exact_siblings): the open leaves of each node's child search are sampled N x N
  // and given their measured colour where it matters, as the CTM's limb estimates
  // (methods/shared/limb_estimates.hpp): estimate nodes. 0: none.
  int estimate_samples = 0;
  // With estimate_samples > 0: a reflection the search sees in at most this many output pixels
  // is measured by the estimates, not traced (CtmOptions::measure_below_px). 0: all traced.
  size_t measure_below_px = 0;
  // Keep each node's open leaves (TreeNode::open_leaves), for a method that samples them itself
  // (mzm: the ray tracer along the mirror rays of the samples there).
  bool keep_open_leaves = false;
  int threads = 0;
  bool progress = false;
  const char* label = "tree";
};

struct TreeNode {
  std::vector<int> string;  // S0 first, the directly seen sphere last
  int level = 0;
  double weight = 1;          // product of the mirrors' reflectances (S1 .. Sn)
  Rgb own{0.0};               // flat shading's own term: weight * C(S0)
  Rgb escape{0.0};            // weight * K(S0) * background where S0's mirror ray escapes, below
                              // max_depth (the ray tracer's escape term)
  Region paint;               // the region the method paints: see exact_siblings (for a base
                              // sphere, the whole outline when false: hidden parts are painted over)
  std::vector<int> children;  // indices into the same subtree, in sphere index order
  bool sampled = false;       // not searched for reflections (TreeOptions::sample_below_area)
  // A limb estimate (TreeOptions::estimate_samples): `paint` is a piece of the parent's cell that
  // adds `estimate_change`, its measured colour minus what the cell showed; no own term, no
  // children.
  bool estimate = false;
  Rgb estimate_change{0.0};
  // The leaves of its child search that may hold reflections thinner than the search's samples
  // (TreeOptions::keep_open_leaves; region/child_search.hpp), all of one size.
  std::vector<Box2> open_leaves;
};

// One base sphere's reflections; nodes[0] is the base sphere, children after their parents.
struct Subtree {
  int sphere = -1;
  std::vector<TreeNode> nodes;
};

struct ReflectionTree {
  Grid grid{1.0};
  std::vector<Subtree> bases;  // in scene order; empty subtrees for spheres outside the image
  size_t node_count() const;
};

ReflectionTree build_reflection_tree(const Scene& scene, const TreeOptions& options);

}  // namespace catoptric
