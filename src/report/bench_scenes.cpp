#include "report/bench_scenes.hpp"

#include <cmath>

#include "scene/scene_load.hpp"

namespace catoptric::bench {
namespace {

Sphere make_ball(const std::string& name, Vec3 centre, double radius, Rgb colour, double k) {
  return make_sphere(name, centre, radius, colour, k);
}

// Two or three grey-ish mirrors in front of the default camera (eye at z = 10, fov 40, 4:3).
Scene framed(std::vector<Sphere> spheres, int depth) {
  Scene s;
  s.width = 640;
  s.height = 480;
  s.max_depth = depth;
  s.background = {0.05, 0.05, 0.1};
  s.spheres = std::move(spheres);
  return s;
}

}  // namespace

std::vector<StabilityScene> stability_scenes(const std::string& samples) {
  const Rgb red{0.7, 0.2, 0.15}, blue{0.15, 0.25, 0.8}, green{0.15, 0.6, 0.2};
  std::vector<StabilityScene> v;
  v.push_back({"near-touching", "two unit mirrors 1e-6 apart, d = 3",
               framed({make_ball("A", {-1.0000005, 0, 0}, 1, red, 0.6),
                       make_ball("B", {1.0000005, 0, 0}, 1, blue, 0.6)},
                      3)});
  v.push_back({"grazing rim", "B behind A: its reflection a crescent hugging A's rim, d = 3",
               framed({make_ball("A", {0, 0, 0}, 1, red, 0.7),
                       make_ball("B", {0.3, 0, -4}, 1.5, blue, 0.6)},
                      3)});
  v.push_back(
      {"EO line behind", "B's centre on the eye-mirror axis behind A: annulus, d = 3",
       framed({make_ball("A", {0, 0, 0}, 1, red, 0.7), make_ball("B", {0, 0, -4}, 1.5, blue, 0.6)},
              3)});
  v.push_back(
      {"EO line in front", "B between the eye and A on the axis: concentric disc, d = 3",
       framed({make_ball("A", {0, 0, 0}, 1, red, 0.7), make_ball("B", {0, 0, 4}, 0.5, blue, 0.6)},
              3)});
  v.push_back(
      {"sub-pixel", "tiny far B (r = 0.01): reflections below a pixel, d = 3",
       framed({make_ball("A", {0, 0, 0}, 1, red, 0.7), make_ball("B", {6, 3, -2}, 0.01, blue, 0.6)},
              3)});
  const Scene two = load_scene_file(samples + "/two-spheres.json").scene;
  v.push_back({"scale 1e-6", "two-spheres sample scaled by 1e-6", scaled_scene(two, 1e-6)});
  v.push_back({"scale 1e6", "two-spheres sample scaled by 1e6", scaled_scene(two, 1e6)});
  {
    Scene s = two;
    s.camera.eye = {0, 0, 1e4};
    s.camera.fov_deg = 40.0 * 10 / 1e4;
    v.push_back({"far eye", "two-spheres seen from 1e4 with fov 0.04 deg", s});
  }
  {
    Scene s = framed(
        {make_ball("A", {0, 0, 0}, 1, red, 0.7), make_ball("B", {0.8, 0, 1.6}, 0.3, blue, 0.6)}, 3);
    s.camera.eye = {0, 0, 1.001};
    s.camera.fov_deg = 120;
    v.push_back({"eye near sphere", "eye 1e-3 above A's surface, fov 120, d = 3", s});
  }
  for (int d : {8, 12}) {
    v.push_back({"level " + std::to_string(d), "close pair, gap 0.1, d = " + std::to_string(d),
                 framed({make_ball("A", {-1.05, 0, 0}, 1, red, 0.8),
                         make_ball("B", {1.05, 0, 0}, 1, blue, 0.8)},
                        d)});
  }
  {
    // Two weak points in one scene, built around one mirror ray of A: it enters the huge B
    // (radius 10, beside the eye) at t = 3 and meets the small C at t = 8.3, so B is in front
    // there while C's centre (9.5 from A's) is nearer than B's (11.5): the thesis's painter's
    // order (ch. 5: by centre distance from the mirror) paints C over B, on a few pixels. And
    // B's outline in the image is a hyperbola, not an ellipse (the eye sees B over 120 deg).
    const Vec3 eye{0, 0, 10}, p = normalize(Vec3(0.3, 0, 1));
    const Vec3 d = normalize(p - eye);
    const Vec3 m = d - 2 * dot(d, p) * p;  // the mirror ray at p
    Scene s = framed({make_ball("A", {0, 0, 0}, 1, {0.15, 0.15, 0.15}, 0.85),
                      make_ball("B", p + 5.0 * m + Vec3(0, 9.8, 0), 10, green, 0.2),
                      make_ball("C", p + 8.5 * m, 0.3, red, 0.2)},
                     2);
    s.camera.eye = eye;
    s.camera.fov_deg = 12;
    v.push_back({"huge sphere by the eye",
                 "B (r = 10) beside the eye, outline a hyperbola; C nearer A than B by centre "
                 "but behind B along some mirror rays (the thesis's painter's order), d = 2",
                 s});
  }
  v.push_back({"thesis painter's order",
               "samples/thesis-order-failure.json (docs/mpa.md): the farther-centred Q is in front "
               "in the mirror M",
               load_scene_file(samples + "/thesis-order-failure.json").scene});
  return v;
}

}  // namespace catoptric::bench
