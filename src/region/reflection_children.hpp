// The step every reflection method repeats: from a node (a reflection string and its region),
// the regions of its children, the reflections of the other spheres in its sphere S0. Shared
// by the CTM and by the painter's, z-buffer and scan-plane methods (src/methods).
#pragma once

#include <string>
#include <vector>

#include "contour/reflection_field.hpp"
#include "region/region.hpp"
#include "scene/sphere_bvh.hpp"
#include "region/traced_region.hpp"
#include "core/ray.hpp"
#include "scene/camera.hpp"
#include "scene/scene.hpp"

namespace catoptric {

// Upper bounds on what a subtree of reflections can add to a pixel, for pruning nodes whose
// largest possible contribution is under half a grey level.
class ContributionBounds {
 public:
  ContributionBounds(const Scene& scene, int max_depth);
  // The largest colour a child showing `sphere` at mirror weight `weight` (product of the
  // reflectances of its mirrors) can add, with `remaining` further levels below it.
  Rgb child_bound(int sphere, double weight, int remaining) const;

 private:
  const Scene& scene_;
  std::vector<Rgb> subtree_max_;  // [L]: the largest colour any chain of L more levels can add
};

// The mirror ray leaving S0 of `string` (S0 first) for the eye ray through p, with the chain
// forced through Sn .. S0 and every other sphere ignored. False where the chain misses.
bool forced_mirror_ray(const Scene& scene, const Camera& cam, const std::vector<int>& string,
                       Vec2 p, Ray& out);

// `child` (a sphere index) prepended to the parent's string.
std::vector<int> child_string(int child, const std::vector<int>& parent_string);

struct ChildRegion {
  int sphere = -1;
  Region region;      // R(child) inside the parent region passed in, not yet minus siblings
  double bound = 0;   // the largest colour (per channel) its subtree can add (ContributionBounds)
};

struct ChildRegionStats {
  size_t possible = 0;             // n - 1 per node
  size_t culled = 0;               // ruled out by the certified bounds, never traced
  size_t candidates = 0;           // traced
  size_t empty = 0, pruned_contribution = 0;
  size_t cells = 0;                // search cells evaluated
  double trace_seconds = 0;
  size_t lattice = 0;              // regions with loops the tracer followed on its lattice
  size_t unresolved = 0;           // search leaves where a candidate may lie in an unseen sliver
  size_t measured = 0;             // candidates seen in too few leaves to trace (measured_leaves)
  // The distinct search leaves where a candidate that was not built is unresolved (one box
  // however many candidates it leaves open), and those a measured candidate, or one traced
  // empty, was seen in: where the node's cell may hold reflections that were not traced.
  std::vector<Box2> unresolved_leaves;
  // The search's open leaves not handed on: every candidate unresolved there was built, so
  // their samples can show only the node's own colour or a built child (child_regions).
  std::vector<Box2> built_leaves;
};

// The non-empty children of the node (parent_string, parent_region), each clipped to
// parent_region, in sphere index order. Children whose bound is under `min_contribution` are
// skipped. `weight` is the parent's mirror weight (1 for a base sphere), `remaining` the levels
// left below the children. Regions are traced to `tol` (image-plane units). The search's leaves
// are the `leaf` rectangles from the image's lower left corner: the output pixels (4 tol square
// when the tolerance is a quarter of the output pixel; larger when the geometry is traced finer
// than the output's pixel, as for a picture drawn smaller than its scene).
// A pixel wider or taller than kMostLeafTols tol is searched in leaves of a half, a quarter, ...
// of it, the largest that are at most that.
// `measured_leaves` > 0: a candidate the search sees in at most that many leaves and in no
// larger cell is not traced; the leaves it was seen in join stats->unresolved_leaves (the
// search certified it absent from every other cell, so its region, if any, lies in those
// leaves and the unresolved ones), for the caller to sample. Only for callers that sample them.
inline constexpr double kMostLeafTols = 16;
std::vector<ChildRegion> child_regions(const Scene& scene, const Camera& cam,
                                       const std::vector<int>& parent_string,
                                       const Region& parent_region, double weight, int remaining,
                                       const ContributionBounds& bounds, double min_contribution,
                                       double tol, Vec2 leaf, ChildRegionStats* stats,
                                       size_t lattice_cells = kDefaultLatticeCells,
                                       const SphereBvh* spheres = nullptr,
                                       size_t measured_leaves = 0);

// The same by the exhaustive method this replaced: every candidate traced by the general
// contour tracer over the parent's box (src/contour/contour_trace.hpp). The tests' oracle.
std::vector<ChildRegion> child_regions_exhaustive(const Scene& scene, const Camera& cam,
                                                  const std::vector<int>& parent_string,
                                                  const Region& parent_region, double weight,
                                                  int remaining, const ContributionBounds& bounds,
                                                  double min_contribution, double tol,
                                                  ChildRegionStats* stats);

// Which sibling is in front, exactly: on each connected piece of each pairwise overlap one
// forced mirror ray decides (geometry-notes section 2). Returns, per child, the union of the
// overlap pieces where another sibling hides it. The pairs whose boxes meet come from CGAL's box
// intersection, and their overlaps are cut on up to `threads` threads (the same regions for any
// count): the eye's children are every base sphere of a protein.
std::vector<Region> hidden_by_siblings(const Scene& scene, const Camera& cam,
                                       const std::vector<int>& parent_string,
                                       const std::vector<ChildRegion>& children, int threads = 1);

// The same applied: each child's region minus the pieces where a sibling hides it. A child may
// be left empty.
void subtract_hidden_by_siblings(const Scene& scene, const Camera& cam,
                                 const std::vector<int>& parent_string,
                                 std::vector<ChildRegion>& children, int threads = 1);

// Front-to-back order of the base spheres (indices into scene.spheres): by the power of the
// eye |c - e|^2 - r^2, exact for disjoint spheres (orthographic: the centre's depth).
std::vector<int> base_sphere_order(const Scene& scene);

// A base sphere's visible part, and which sphere it is.
struct VisibleBase {
  int sphere = -1;
  Region visible;
};
// The base spheres' visible parts, front to back (base_sphere_order): each sphere's region in
// `outlines` (indexed by sphere, as base_regions gives them) within `image`, minus the regions
// of the spheres in front of it. Only those whose boxes meet its own can take anything away, so
// each is cut by its few neighbours (found by CGAL's box intersection) in one Clipper call, on
// up to `threads` threads, instead of by the growing union of everything in front, which is
// quadratic in the number of spheres (a scan-plane picture of a 2 084-atom protein spent 72% of
// its time there). Every sphere gets an entry; `visible` is empty where nothing of it shows.
std::vector<VisibleBase> visible_bases(const Scene& scene, const std::vector<Region>& outlines, const Region& image,
                                       int threads);

}  // namespace catoptric
