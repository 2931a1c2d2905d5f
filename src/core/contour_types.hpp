// The contour of one connected component of a reflection region in the image plane, shared by
// the level-1 rotating-plane method (src/reflect/) and the general contour tracer (src/contour/).
#pragma once

#include <vector>

#include "core/bezier.hpp"
#include "core/vec.hpp"

namespace catoptric {

struct ContourComponent {
  std::vector<Vec2> points;   // points on the true contour, ordered around the component
  CubicChain beziers;         // closed chain of cubics fitted to `points` within the tolerance
  bool touches_parent_boundary = false;  // part of the contour is the parent region's outline
};

}  // namespace catoptric
