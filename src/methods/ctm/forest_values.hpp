// Conversions from the engine's GLM values to the forest's plain types, shared by the CTM's
// forest writers.
#pragma once

#include <algorithm>
#include <vector>

#include "forest/forest.hpp"
#include "scene/scene.hpp"

namespace catoptric {

inline forest::Point to_point(const Vec2& v) { return {v.x, v.y}; }
inline forest::Colour to_colour(const Rgb& c) { return {c.x, c.y, c.z}; }

// A straight segment as a cubic: control points on the chord at 1/3 and 2/3.
inline forest::Bezier straight_cubic(const Vec2& a, const Vec2& b) {
  return {{to_point(a), to_point(a + (b - a) / 3.0), to_point(a + 2.0 * (b - a) / 3.0), to_point(b)}};
}

}  // namespace catoptric
