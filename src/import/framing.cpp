#include "import/framing.hpp"

#include <gemmi/eig3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace catoptric::import {
namespace {

glm::dmat3 rotation(const Vec3& axis, double degrees) {
  const double a = degrees * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
  const Vec3 k = axis;
  glm::dmat3 m(1.0);
  // Rodrigues: R = I cos a + sin a [k]x + (1 - cos a) k k^T, columns written out.
  for (int col = 0; col < 3; ++col) {
    Vec3 e(0.0);
    e[col] = 1.0;
    m[col] = e * c + glm::cross(k, e) * s + k * glm::dot(k, e) * (1 - c);
  }
  return m;
}

}  // namespace

glm::dmat3 principal_axes(const glm::dmat3& a) {
  const gemmi::SMat33<double> sym{a[0][0], a[1][1], a[2][2], a[1][0], a[2][0], a[2][1]};
  double values[3];
  const gemmi::Mat33 v = gemmi::eigen_decomposition(sym, values);  // eigenvectors as columns
  std::array<int, 3> order{0, 1, 2};
  std::sort(order.begin(), order.end(), [&](int i, int j) { return values[i] > values[j]; });
  glm::dmat3 out;
  for (int k = 0; k < 2; ++k) {
    Vec3 e(v[0][order[k]], v[1][order[k]], v[2][order[k]]);
    int big = 0;
    for (int c = 1; c < 3; ++c)
      if (std::fabs(e[c]) > std::fabs(e[big]) + 1e-12) big = c;
    out[k] = normalize(e[big] < 0 ? -e : e);
  }
  out[2] = glm::cross(out[0], out[1]);
  return out;
}

Framing frame_spheres(const std::vector<Vec3>& centres, const std::vector<double>& radii,
                      Vec3 view_deg, int width, int height, double fov_deg, double margin) {
  const double n = double(centres.size());
  const Vec3 mean = std::accumulate(centres.begin(), centres.end(), Vec3(0.0)) / n;
  glm::dmat3 cov(0.0);
  for (const Vec3& p : centres) cov += glm::outerProduct(p - mean, p - mean) / n;
  const glm::dmat3 axes = principal_axes(cov);
  // Turning the molecule by R in screen coordinates is turning the camera's axes by R^T.
  const glm::dmat3 turn = rotation({0, 0, 1}, view_deg.z) * rotation({0, 1, 0}, view_deg.y) *
                          rotation({1, 0, 0}, view_deg.x);
  const glm::dmat3 basis = axes * glm::transpose(turn);
  Framing f;
  f.right = basis[0];
  f.up = basis[1];
  f.back = basis[2];
  // Extent on the screen's axes, balls included.
  Vec3 lo(INFINITY), hi(-INFINITY);
  for (size_t i = 0; i < centres.size(); ++i) {
    const Vec3 q = glm::transpose(basis) * (centres[i] - mean);
    lo = glm::min(lo, q - radii[i]);
    hi = glm::max(hi, q + radii[i]);
  }
  if (width <= 0 || height <= 0) {
    const double aspect = std::clamp((hi.x - lo.x) / std::max(hi.y - lo.y, 1e-9), 0.5, 2.0);
    width = aspect >= 1 ? 800 : std::max(1, int(std::lround(800 * aspect)));
    height = aspect >= 1 ? std::max(1, int(std::lround(800 / aspect))) : 800;
  }
  f.width = width;
  f.height = height;
  // Aim at the middle of the screen-plane extent, then back off until every ball fits: a ball
  // at screen coordinates (x, y, z) and radius r lies inside the box |X| <= |x| + r at depths
  // no nearer than z + r, so D >= z + r + (|x| + r) / tan(half angle) keeps it in view.
  const Vec3 mid((lo.x + hi.x) / 2, (lo.y + hi.y) / 2, 0.0);
  const double ty = std::tan(fov_deg * M_PI / 360.0) / (1.0 + margin);
  const double tx = ty * width / height;
  double distance = 0;
  for (size_t i = 0; i < centres.size(); ++i) {
    const Vec3 q = glm::transpose(basis) * (centres[i] - mean) - mid;
    const double r = radii[i];
    distance = std::max(
        {distance, q.z + r + (std::fabs(q.x) + r) / tx, q.z + r + (std::fabs(q.y) + r) / ty});
  }
  const Vec3 target = mean + basis * mid;
  f.camera.projection = Projection::kPerspective;
  f.camera.look_at = target;
  f.camera.eye = target + distance * f.back;
  f.camera.up = f.up;
  f.camera.fov_deg = fov_deg;
  return f;
}

}  // namespace catoptric::import
