// Finding every component of a reflection region: start points on its outline, at least one per
// component more than `min_feature` across (the first half of contour_trace.hpp's algorithm).
//
// A quadtree over the field's window with five samples per cell (centre, corners). A cell is
// dropped only when one sample certifies it: its deciding stage keeps its sign over the whole
// cell by a Lipschitz bound, |v| > kSafety * L * distance to the farthest cell point, with L the
// largest sampled gradient norm times kSafety (2). A cell crossed by one smooth arc of one
// stage (other stages certified, that stage's gradients within 25 %) stops and gives a start point;
// other cells are refined down to `min_feature`. Leaves with inside and outside samples give a
// start point by bisection; leaves with every sample outside run a few Newton steps towards the zero
// of their failing stage (a valley probe), which finds slivers narrower than the leaf.
#pragma once

#include <vector>

#include "contour/reflection_field.hpp"

namespace catoptric {

struct OutlineStart {
  Vec2 p;        // on the outline (inside end of a bisection to 1e-14 of the scale)
  Vec2 outside;  // the outside end, which names the stage of the outline there
  double size;   // half size of the quadtree cell it came from
};

struct StartSearch {
  std::vector<OutlineStart> starts;
  size_t cells = 0;  // quadtree cells visited
};

StartSearch find_outline_starts(const ReflectionField& field, double min_feature);

}  // namespace catoptric
