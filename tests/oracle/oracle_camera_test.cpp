// The engine's camera (src/scene/camera.hpp) against the oracle's, written independently from
// the spec: the image-plane basis and eye rays of 40 random tilted cameras, perspective and
// orthographic (rolled, `up` neither unit nor perpendicular to the view), loaded by the engine
// from the JSON the oracle writes.
#include <gtest/gtest.h>

#include "oracle/oracle_random.hpp"
#include "scene/camera.hpp"
#include "scene/scene_load.hpp"

namespace catoptric {
namespace {

void expect_close(const Vec3& a, const oracle::V3& b, double tol, const std::string& what) {
  EXPECT_NEAR(a.x, b.x, tol) << what;
  EXPECT_NEAR(a.y, b.y, tol) << what;
  EXPECT_NEAR(a.z, b.z, tol) << what;
}

TEST(OracleCamera, EngineBasisAndEyeRaysMatchOnTiltedCameras) {
  for (int k = 0; k < 40; ++k) {
    const bool ortho = k % 2 == 1;
    const oracle::OScene os = oracle::random_scene(uint64_t(9000 + k), ortho);
    const Camera cam(parse_scene(oracle::scene_json(os), "camera.json").scene);
    const oracle::Tracer t(os);
    const oracle::Basis& b = t.basis();
    const std::string name =
        std::string(ortho ? "orthographic " : "perspective ") + std::to_string(k);
    ASSERT_EQ(cam.projection() == Projection::kOrthographic, ortho) << name;
    expect_close(cam.forward(), b.f, 1e-15, name + " f");
    expect_close(cam.right(), b.r, 1e-15, name + " r");
    expect_close(cam.up(), b.u, 1e-15, name + " u");
    EXPECT_NEAR(cam.half_width(), b.w, 1e-15 * b.w) << name;
    EXPECT_NEAR(cam.half_height(), b.h, 1e-15 * b.h) << name;
    const double scale = glm::length(os.camera.eye) + b.w + b.h;
    for (double x : {-b.w, -0.3 * b.w, 0.0, 0.8 * b.w})
      for (double y : {-b.h, 0.1 * b.h, b.h}) {
        const Ray e = cam.eye_ray(x, y);
        const oracle::ORay o = t.eye_ray(x, y);
        expect_close(e.origin, o.origin, 1e-14 * scale, name + " origin");
        expect_close(e.dir, o.dir, 1e-15, name + " direction");
      }
  }
}

}  // namespace
}  // namespace catoptric
