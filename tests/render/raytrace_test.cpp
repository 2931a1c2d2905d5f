// The reference ray tracer against pixels computed by hand, and against an independent
// textbook tracer written here from the law of reflection.
#include <gtest/gtest.h>

#include <cmath>

#include "methods/method.hpp"
#include "methods/rt/rt_method.hpp"
#include "methods/rt/raytrace.hpp"
#include "test_support.hpp"

namespace catoptric {
namespace {

constexpr double kTol = 1e-12;

void expect_rgb_near(const Rgb& got, const Rgb& want, double tol = kTol) {
  EXPECT_NEAR(got.x, want.x, tol);
  EXPECT_NEAR(got.y, want.y, tol);
  EXPECT_NEAR(got.z, want.z, tol);
}

using test::make_sphere;

Scene lone_sphere() {
  Scene s;
  s.camera.eye = {0, 0, 10};
  s.width = s.height = 65;  // odd: the centre pixel's centre is exactly (0, 0)
  s.background = {0.1, 0.2, 0.3};
  s.spheres = {make_sphere("A", {0, 0, 0}, 1.0, {0.2, 0.4, 0.6}, 0.5)};
  return s;
}

TEST(RayTracer, CentrePixelOfLoneSphereFlat) {
  const Scene s = lone_sphere();
  Image img(65, 65);
  RenderRequest req;
  req.width = req.height = 65;
  render_raytrace(s, req, img);
  // The eye ray meets the sphere head-on; its mirror ray returns to the eye and escapes:
  // C = C(A) + K(A) * background.
  const double* p = img.at(32, 32);
  expect_rgb_near({p[0], p[1], p[2]}, Rgb(0.2 + 0.5 * 0.1, 0.4 + 0.5 * 0.2, 0.6 + 0.5 * 0.3));
  // A corner pixel misses everything: the background alone.
  const double* q = img.at(0, 0);
  expect_rgb_near({q[0], q[1], q[2]}, s.background);
}

TEST(RayTracer, CentrePixelOfLoneSpherePhong) {
  Scene s = lone_sphere();
  s.shading = Shading::kPhong;
  s.ambient = 0.1;
  s.lights = {{normalize(Vec3(0, 0, 1)), {1, 1, 1}}};
  s.spheres[0].diffuse = 0.8;
  s.spheres[0].specular = 0.5;
  s.spheres[0].shininess = 10;
  const RayTracer rt(s);
  // n = l = r = (0,0,1): ambient 0.1 c + diffuse 0.8 c + specular 0.5, plus K * background.
  const Rgb c = s.spheres[0].color;
  expect_rgb_near(rt.shade_point(0, 0), 0.9 * c + Rgb(0.5) + 0.5 * s.background);
  // A light from behind contributes nothing (n.l < 0, r.l < 0): ambient only.
  s.lights = {{normalize(Vec3(0, 0, -1)), {1, 1, 1}}};
  const RayTracer rt2(s);
  expect_rgb_near(rt2.shade_point(0, 0), 0.1 * c + 0.5 * s.background);
}

// A textbook tracer, written independently: standard quadratic roots, explicit reflection.
struct Textbook {
  const Scene& s;
  int hit(const Vec3& o, const Vec3& d, int skip, double& t_out) const {
    int best = -1;
    t_out = INFINITY;
    for (int i = 0; i < int(s.spheres.size()); ++i) {
      if (i == skip) continue;
      const Vec3 oc = o - s.spheres[i].center;
      const double b = dot(oc, d), c = dot(oc, oc) - s.spheres[i].radius * s.spheres[i].radius;
      const double disc = b * b - c;
      if (disc < 0) continue;
      const double t = -b - std::sqrt(disc);
      if (t > 0 && t < t_out) {
        t_out = t;
        best = i;
      }
    }
    return best;
  }
  // Sphere sequence seen along the eye ray direction d from o, up to `levels` hits.
  std::vector<int> chain(Vec3 o, Vec3 d, int levels, std::vector<Vec3>* dirs = nullptr) const {
    std::vector<int> out;
    int skip = -1;
    for (int k = 0; k < levels; ++k) {
      double t;
      const int i = hit(o, d, skip, t);
      if (i < 0) break;
      out.push_back(i);
      const Vec3 p = o + t * d;
      const Vec3 n = (p - s.spheres[i].center) / s.spheres[i].radius;
      d = d - 2.0 * dot(d, n) * n;  // law of reflection
      o = p;
      skip = i;
      if (dirs) dirs->push_back(d);
    }
    return out;
  }
};

Scene two_spheres() {
  Scene s;
  s.camera.eye = {0, 0, 10};
  s.background = {0.05, 0.1, 0.15};
  s.spheres = {make_sphere("A", {-1.2, 0, 0}, 1.0, {0.8, 0.2, 0.2}, 0.6),
               make_sphere("B", {1.3, 0.2, -0.5}, 0.9, {0.2, 0.3, 0.9}, 0.5)};
  return s;
}

// Finds an image point whose eye ray hits A then B then escapes, by scanning with the textbook
// tracer along the line y = 0.
Vec2 point_in_reflection_of_b_in_a(const Scene& s, const Camera& cam) {
  const Textbook tb{s};
  for (double x = 0; x > -1; x -= 1e-3) {
    const Ray r = cam.eye_ray(x, 0.0);
    if (tb.chain(r.origin, r.dir, 3) == std::vector<int>{0, 1}) return {x, 0.0};
  }
  ADD_FAILURE() << "no pixel of reflection BA found";
  return {0, 0};
}

TEST(RayTracer, FirstReflectionOfTwoSpheresAndDepthCutOff) {
  Scene s = two_spheres();
  const Camera cam(s);
  const Vec2 p = point_in_reflection_of_b_in_a(s, cam);
  const Rgb ca = s.spheres[0].color, cb = s.spheres[1].color, bg = s.background;
  const double ka = s.spheres[0].reflectance, kb = s.spheres[1].reflectance;
  const Rgb want[] = {
      ca,                             // depth 0: bare sphere
      ca + ka * cb,                   // depth 1: B seen in A, B's own colour only
      ca + ka * (cb + kb * bg),       // depth 2: B's mirror ray escapes
      ca + ka * (cb + kb * bg),       // depth 3: nothing further
  };
  for (int d = 0; d <= 3; ++d) {
    const RayTracer rt(s, d);
    expect_rgb_near(rt.shade_point(p.x, p.y), want[d]);
  }
}

TEST(RayTracer, ReflectionGeometryMatchesLawOfReflection) {
  const Scene s = two_spheres();
  const RayTracer rt(s, 5);
  const Textbook tb{s};
  std::vector<ChainHit> hits;
  int compared = 0;
  for (double x = -0.36; x <= 0.36; x += 0.00337)
    for (double y = -0.3; y <= 0.3; y += 0.00491) {
      rt.chain(x, y, hits);
      const Ray r = rt.camera().eye_ray(x, y);
      const std::vector<int> want = tb.chain(r.origin, r.dir, 6);
      ASSERT_EQ(hits.size(), want.size()) << x << "," << y;
      for (size_t k = 0; k < want.size(); ++k) EXPECT_EQ(hits[k].sphere, want[k]);
      compared += int(want.size() > 1);
    }
  EXPECT_GT(compared, 100);  // the grid really crossed reflections
}

TEST(RayTracer, MirrorRayEscapingAddsReflectanceTimesBackground) {
  Scene s = lone_sphere();
  s.background = {1, 1, 1};
  const RayTracer rt(s, 1);
  // Every hit on a lone sphere reflects into empty space: C + K * background, everywhere.
  for (double x : {0.0, 0.05, -0.07})
    expect_rgb_near(rt.shade_point(x, 0.02), s.spheres[0].color + 0.5 * Rgb(1.0));
  s.spheres[0].reflectance = 0.0;
  const RayTracer rt0(s);
  expect_rgb_near(rt0.shade_point(0, 0), s.spheres[0].color);
}

TEST(RayTracer, OrthographicRays) {
  Scene s;
  s.camera.projection = Projection::kOrthographic;
  s.camera.eye = {0, 0, 10};
  s.camera.height = 4;
  s.width = 80;
  s.height = 40;
  s.background = {0.01, 0.02, 0.03};
  s.spheres = {make_sphere("A", {-1.5, 0, 0}, 1.0, {0.5, 0.1, 0.1}, 0.4),
               make_sphere("B", {1.5, 0, 0}, 1.0, {0.1, 0.1, 0.5}, 0.3)};
  const Camera cam(s);
  EXPECT_DOUBLE_EQ(cam.half_height(), 2.0);
  EXPECT_DOUBLE_EQ(cam.half_width(), 4.0);
  const Ray r = cam.eye_ray(0.3, -0.7);
  expect_rgb_near(r.origin, Vec3(0.3, -0.7, 10));
  expect_rgb_near(r.dir, Vec3(0, 0, -1));
  // Head-on at A's axis: the mirror ray returns straight up and escapes.
  const RayTracer rt(s);
  expect_rgb_near(rt.shade_point(-1.5, 0), s.spheres[0].color + 0.4 * s.background);
  // At 45 degrees on A the mirror ray leaves along +x at height sin 45 < 1 and meets B,
  // whose normal there, n = (-cos a, 0, sin a) with sin a = sqrt(1/2), sends it back up.
  const double h = std::sqrt(0.5);
  const RayTracer rt1(s, 1);
  expect_rgb_near(rt1.shade_point(-1.5 + h, 0), s.spheres[0].color + 0.4 * s.spheres[1].color);
  // B hit at (1.5 - cos a, 0, sin a) with sin a = h: n = (-h, 0, h); d = (1,0,0) -> (0,0,1).
  const RayTracer rt2(s, 2);
  expect_rgb_near(rt2.shade_point(-1.5 + h, 0),
                  s.spheres[0].color + 0.4 * (s.spheres[1].color + 0.3 * s.background), 1e-9);
}

TEST(RayTracer, PixelCentresAndCameraBasisFollowTheSpec) {
  Scene s = two_spheres();
  s.camera.eye = {3, 4, 9};
  s.camera.look_at = {0.5, -0.5, 0};
  s.camera.up = {0.1, 1, 0.2};
  s.camera.fov_deg = 50;
  s.width = 300;
  s.height = 200;
  const Camera cam(s);
  const Vec3 f = normalize(s.camera.look_at - s.camera.eye);
  const Vec3 r = normalize(cross(f, s.camera.up));
  const Vec3 u = cross(r, f);
  const double h = std::tan(25.0 * std::acos(-1.0) / 180.0), w = h * 1.5;
  EXPECT_NEAR(cam.half_height(), h, 1e-15);
  EXPECT_NEAR(cam.half_width(), w, 1e-15);
  const PixelGrid g(300, 200, w, h);
  for (int i : {0, 17, 299})
    EXPECT_NEAR(g.x_at(i), (2 * (i + 0.5) / 300 - 1) * w, 1e-15);
  for (int j : {0, 101, 199})
    EXPECT_NEAR(g.y_at(j), (1 - 2 * (j + 0.5) / 200) * h, 1e-15);
  const Ray ray = cam.eye_ray(g.x_at(5), g.y_at(7));
  expect_rgb_near(ray.dir, normalize(f + g.x_at(5) * r + g.y_at(7) * u), 1e-15);
  expect_rgb_near(ray.origin, s.camera.eye);
  // project() inverts eye_ray.
  const Vec2 back = cam.project(ray.origin + 7.0 * ray.dir);
  EXPECT_NEAR(back.x, g.x_at(5), 1e-14);
  EXPECT_NEAR(back.y, g.y_at(7), 1e-14);
}

// A tilted orthographic camera, worked out by hand: looking down -z with up = 2 (1, 1, 0), so
// f = (0, 0, -1), r = (1, -1, 0) / sqrt 2, u = r x f = (1, 1, 0) / sqrt 2; height 4 gives
// h = 2 and w = 3 at 300 x 200. Every eye ray has direction f and starts at eye + x r + y u.
TEST(RayTracer, TiltedOrthographicCameraBasisFollowsTheSpec) {
  Scene s = two_spheres();
  s.camera.projection = Projection::kOrthographic;
  s.camera.eye = {1, 2, 3};
  s.camera.look_at = {1, 2, -1};
  s.camera.up = {2, 2, 0};
  s.camera.height = 4;
  s.width = 300;
  s.height = 200;
  const Camera cam(s);
  const double k = 1 / std::sqrt(2.0);
  expect_rgb_near(cam.forward(), {0, 0, -1}, 1e-15);
  expect_rgb_near(cam.right(), {k, -k, 0}, 1e-15);
  expect_rgb_near(cam.up(), {k, k, 0}, 1e-15);
  EXPECT_NEAR(cam.half_height(), 2.0, 1e-15);
  EXPECT_NEAR(cam.half_width(), 3.0, 1e-15);
  // Pixel (0, 0): x = (1/300 - 1) 3 = -2.99, y = (1 - 1/200) 2 = 1.99.
  const PixelGrid g(300, 200, 3.0, 2.0);
  EXPECT_NEAR(g.x_at(0), -2.99, 1e-15);
  EXPECT_NEAR(g.y_at(0), 1.99, 1e-15);
  const Ray ray = cam.eye_ray(g.x_at(0), g.y_at(0));
  expect_rgb_near(ray.dir, {0, 0, -1}, 1e-15);
  expect_rgb_near(ray.origin, {1 + (-2.99 + 1.99) * k, 2 + (2.99 + 1.99) * k, 3}, 1e-14);
  // project() inverts eye_ray (a parallel projection).
  const Vec2 back = cam.project(ray.origin + 5.0 * ray.dir);
  EXPECT_NEAR(back.x, -2.99, 1e-14);
  EXPECT_NEAR(back.y, 1.99, 1e-14);
  // A picture through it: a small sphere on the ray of pixel (0, 0), centred 3 units down it,
  // is hit at that pixel's centre and nowhere near the middle of the image.
  s.spheres = {make_sphere("A", ray.origin + 3.0 * ray.dir, 0.02, {0.9, 0.1, 0.1}, 0)};
  s.background = {0, 0, 0};
  RenderRequest req;
  req.width = 300, req.height = 200;
  Image img(300, 200);
  render_raytrace(s, req, img);
  EXPECT_NEAR(img.at(0, 0)[0], 0.9, 1e-15);
  EXPECT_EQ(img.at(150, 100)[0], 0.0);
}

TEST(RayTracer, StratifiedSamplesAreTheMeanOfSubPixelCentres) {
  const Scene s = two_spheres();
  const RayTracer rt(s);
  RenderRequest req;
  req.width = 32;
  req.height = 32;
  req.spp = 3;
  Image img(32, 32);
  render_raytrace(s, req, img);
  const PixelGrid g(32, 32, rt.camera().half_width(), rt.camera().half_height());
  for (auto [i, j] : {std::pair{3, 4}, {16, 16}, {10, 20}}) {
    Rgb sum(0.0);
    for (int b = 0; b < 3; ++b)
      for (int a = 0; a < 3; ++a) {
        // Sub-pixel centres at 1/6, 3/6, 5/6 of the pixel square.
        const double x = -g.w + (i + (2 * a + 1) / 6.0) * 2 * g.w / 32;
        const double y = g.h - (j + (2 * b + 1) / 6.0) * 2 * g.h / 32;
        sum += rt.shade_point(x, y);
      }
    const double* p = img.at(i, j);
    expect_rgb_near({p[0], p[1], p[2]}, sum / 9.0, 1e-12);
  }
}

TEST(RayTracer, ResultDoesNotDependOnThreadCount) {
  const Scene s = two_spheres();
  RenderRequest req;
  req.width = 96;
  req.height = 64;
  req.spp = 2;
  Image a(96, 64), b(96, 64);
  req.threads = 1;
  render_raytrace(s, req, a);
  req.threads = 3;
  render_raytrace(s, req, b);
  EXPECT_EQ(a.rgb, b.rgb);  // bit for bit
}

}  // namespace
}  // namespace catoptric
