// Scaling the whole scene (eye, centres, radii, orthographic height) by 1e-3 and 1e3 (and, for
// margin, 1e-6 and 1e6) must give
// the same picture within 1e-9 per channel. The only exceptions allowed are pixels whose sample
// point lies within 1e-9 of the image height from an edge (where the chain of spheres changes);
// the test names each one.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "methods/method.hpp"
#include "methods/rt/rt_method.hpp"
#include "methods/rt/raytrace.hpp"
#include "scene/scene_load.hpp"
#include "test_support.hpp"

namespace catoptric {
namespace {

bool near_edge(const RayTracer& rt, double x, double y, double delta) {
  std::vector<ChainHit> centre, other;
  rt.chain(x, y, centre);
  const double offsets[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
  for (const auto& o : offsets) {
    rt.chain(x + o[0] * delta, y + o[1] * delta, other);
    if (other.size() != centre.size()) return true;
    for (size_t k = 0; k < other.size(); ++k)
      if (other[k].sphere != centre[k].sphere) return true;
  }
  return false;
}

void check_scale_invariance(const std::string& sample, int width) {
  const Scene base = load_scene_file(test::source_path("samples/" + sample)).scene;
  const int height = int(std::lround(double(width) * base.height / base.width));
  RenderRequest req;
  req.width = width;
  req.height = height;
  Image ref(width, height);
  render_raytrace(base, req, ref);
  const RayTracer rt(base);
  const PixelGrid grid(width, height, rt.camera().half_width(), rt.camera().half_height());
  const double delta = 1e-9 * 2 * grid.h;
  for (double s : {1e-3, 1e3, 1e-6, 1e6}) {
    const Scene scaled = scaled_scene(base, s);
    Image img(width, height);
    render_raytrace(scaled, req, img);
    int exceptions = 0;
    for (int j = 0; j < height; ++j)
      for (int i = 0; i < width; ++i) {
        double worst = 0;
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(img.at(i, j)[c] - ref.at(i, j)[c]));
        if (worst <= 1e-9) continue;
        const bool edge = near_edge(rt, grid.x_at(i), grid.y_at(j), delta);
        EXPECT_TRUE(edge) << sample << " scale " << s << ": pixel (" << i << ", " << j
                          << ") differs by " << worst << " and is not within 1e-9 of an edge";
        if (edge) {
          ++exceptions;
          std::cout << "[ exception ] " << sample << " scale " << s << ": pixel (" << i << ", " << j
                    << ") differs by " << worst << "; its sample point is within 1e-9 of an edge\n";
        }
      }
    EXPECT_LE(exceptions, width * height / 1000) << sample << ": too many edge pixels";
  }
}

TEST(ScaleInvariance, FiveBalls) { check_scale_invariance("five-balls.json", 160); }
TEST(ScaleInvariance, Kaleidoscope) { check_scale_invariance("kaleidoscope.json", 160); }
TEST(ScaleInvariance, Orthographic) { check_scale_invariance("orthographic.json", 150); }
TEST(ScaleInvariance, PhongPair) { check_scale_invariance("phong-pair.json", 128); }
TEST(ScaleInvariance, Molecule) { check_scale_invariance("molecule.json", 160); }

}  // namespace
}  // namespace catoptric
