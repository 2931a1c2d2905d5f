// `render --method mpa`: the thesis's modified painter's algorithm (chapter 5).
//
//   render(SPHERE, REFLNLIST, k):
//     [1] clear the area of the k-th reflection
//     [2] stop at the maximum depth
//     [3]-[4] render every reflection of the next level, back to front
//     [5] add in the colour of this reflection
//
// Base spheres are painted back to front by the power of the eye. Regions are the contour
// primitives' polygons (src/methods/shared/reflection_tree.hpp); anti-aliasing uses their exact area
// coverage as alpha: clear is pixel *= (1 - cov), add is pixel += cov * colour. Two orders for
// the reflections inside one mirror (--order, kMpaOrder):
//   "thesis": the thesis's look-up table: the other spheres sorted by distance from the
//            mirror's centre, farthest painted first. Not exact (geometry-notes section 2): a
//            far big sphere can hide a nearer small one.
//   "exact": each reflection painted only where no sibling hides it (hidden_by_siblings, one
//            traced ray per overlap piece). Siblings are then disjoint and the order is moot.
// docs/mpa.md has the details, the differences from the thesis and the measured accuracy.
#pragma once

#include <vector>

#include "methods/method.hpp"

namespace catoptric {

inline const MethodOption kMpaOrder = {
    "order",
    {"exact", "thesis"},
    "mpa: painter's order within a mirror: exact (per overlap piece) or thesis (distance from "
    "the mirror's centre, ch. 5)"};

void render_mpa(const Scene& scene, const RenderRequest& request, RowSink& sink);

// The thesis's pre-computed look-up table (section 5.3): for each sphere, every other sphere
// sorted by the distance of its centre from that sphere's centre, nearest first. Built once,
// O(n^2 log n).
std::vector<std::vector<int>> painter_lookup_table(const Scene& scene);

}  // namespace catoptric
