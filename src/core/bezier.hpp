// Cubic Bezier curves in the image plane, the representation every contour is fitted to.
#pragma once

#include <array>
#include <vector>

#include "core/vec.hpp"

namespace catoptric {

struct Cubic {
  std::array<Vec2, 4> p;

  Vec2 eval(double t) const {
    const double s = 1 - t;
    return s * s * s * p[0] + 3 * s * s * t * p[1] + 3 * s * t * t * p[2] + t * t * t * p[3];
  }
  Vec2 derivative(double t) const {
    const double s = 1 - t;
    return 3 * s * s * (p[1] - p[0]) + 6 * s * t * (p[2] - p[1]) + 3 * t * t * (p[3] - p[2]);
  }
  Vec2 second_derivative(double t) const {
    return 6 * (1 - t) * (p[2] - 2.0 * p[1] + p[0]) + 6 * t * (p[3] - 2.0 * p[2] + p[1]);
  }
  // de Casteljau split at t.
  void split(double t, Cubic& left, Cubic& right) const {
    const Vec2 a = glm::mix(p[0], p[1], t), b = glm::mix(p[1], p[2], t), c = glm::mix(p[2], p[3], t);
    const Vec2 d = glm::mix(a, b, t), e = glm::mix(b, c, t), f = glm::mix(d, e, t);
    left = {{p[0], a, d, f}};
    right = {{f, e, c, p[3]}};
  }
  static Cubic line(const Vec2& a, const Vec2& b) {
    return {{a, a + (b - a) / 3.0, a + 2.0 * (b - a) / 3.0, b}};
  }
};

using CubicChain = std::vector<Cubic>;

}  // namespace catoptric
