// Shared by the mpa, mzm and spa tests: a method's picture against the reference ray tracer
// with 16 x 16 samples, each reference rendered once per ctest run (tests/reference_cache.hpp;
// the methods are checked on the same scenes), and the scenes: the samples, CtmAccuracy's
// random scenes, and the scene where the thesis's centre-distance order is wrong.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "methods/method.hpp"
#include "oracle/oracle_random.hpp"
#include "raster/image_compare.hpp"
#include "reference_cache.hpp"
#include "scene/random_scene.hpp"
#include "scene/scene_load.hpp"
#include "test_support.hpp"

namespace catoptric::test {

using MethodFn = void (*)(const Scene&, const RenderRequest&, RowSink&);

// Sizes: the larger side in pixels, the other by the scene's aspect.
inline RenderRequest sized_request(const Scene& scene, int size) {
  RenderRequest req;
  req.width = scene.width >= scene.height ? size : size * scene.width / scene.height;
  req.height = scene.width >= scene.height ? size * scene.height / scene.width : size;
  return req;
}

// rt --spp 16 at `size`, from the cache (keyed by the scene's content, not by a name).
inline const Image& reference_image(const Scene& scene, int size) {
  RenderRequest ref = sized_request(scene, size);
  ref.spp = 16;
  return rt_reference(scene, ref);
}

// `key` names the case in messages only.
inline ImageDiff method_against_rt(const std::string& key, const Scene& scene, int size,
                                   MethodFn render, RenderRequest tweak) {
  RenderRequest req = sized_request(scene, size);
  req.spp = tweak.spp;
  req.variants = tweak.variants;
  req.threads = tweak.threads;
  Image img(req.width, req.height);
  render(scene, req, img);
  return compare_images(img, reference_image(scene, size));
}

inline void expect_bar(const std::string& name, const ImageDiff& d) {
  EXPECT_LE(d.mean_abs, 1.0 / 255) << name << ": " << d.summary();
  EXPECT_GE(d.within_4, 0.99) << name << ": " << d.summary();
  std::cout << "[ accuracy ] " << name << ": " << d.summary() << "\n";
}

inline Scene sample_scene(const std::string& name) {
  return load_scene_file(source_path("samples/" + name + ".json")).scene;
}

// The random scenes' seeds start here: 1000, or CATOPTRIC_RANDOM_SEED=N to draw other scenes of
// the same kinds (docs/stability.md, "Beyond the families").
inline uint64_t random_seed_base(uint64_t suite) {
  return seed_from_env("CATOPTRIC_RANDOM_SEED", suite);
}

// CtmAccuracy.RandomScenes' set: 2..12 spheres at depths 1..4.
inline std::vector<std::pair<std::string, Scene>> accuracy_random_scenes() {
  const int configs[][2] = {{2, 1}, {3, 4}, {5, 2}, {7, 3}, {12, 1}, {4, 3}};
  std::vector<std::pair<std::string, Scene>> out;
  for (int k = 0; k < 6; ++k) {
    RandomSceneOptions opt;
    opt.spheres = configs[k][0];
    opt.max_depth = configs[k][1];
    out.push_back({"random " + std::to_string(k) + " (" + std::to_string(opt.spheres) +
                       " spheres, depth " + std::to_string(opt.max_depth) + ")",
                   random_scene(random_seed_base(1000) + k, opt)});
  }
  return out;
}

// A tilted orthographic scene (the oracle's generator: 10 spheres at depth 3 seen along a
// random direction with `up` rolled and not perpendicular to it), for every method. Its image
// size is made 4 x the generator's 96 x 128, as the methods' default tolerances follow it.
inline Scene tilted_orthographic_scene() {
  oracle::OScene s = oracle::random_scene(8000, true);
  s.width *= 4, s.height *= 4;
  return parse_scene(oracle::scene_json(s), "tilted-orthographic.json").scene;
}

// Whether the radical plane of spheres a and b (where their powers are equal) cuts sphere m:
// then a ray leaving m meets a first from part of m and b first from the rest, and no order of
// the two that is constant over m (such as the thesis's) can be right everywhere.
inline bool radical_plane_cuts(const Scene& s, int m, int a, int b) {
  const Sphere &M = s.spheres[m], &A = s.spheres[a], &B = s.spheres[b];
  auto diff = [&](Vec3 x) {  // pow_A(x) - pow_B(x), linear in x
    return dot(x - A.center, x - A.center) - A.radius * A.radius - dot(x - B.center, x - B.center) +
           B.radius * B.radius;
  };
  const Vec3 u = normalize(A.center - B.center);  // the extremes of a linear function on M
  return diff(M.center + M.radius * u) * diff(M.center - M.radius * u) < 0;
}

// A big, nearly flat mirror M; above it a big sphere Q and, behind Q as the mirror sees it, a
// smaller sphere P whose centre is nevertheless nearer M's centre (22.85 against 23.39): Q's
// bottom almost touches the mirror while P sits higher on its own. In M, Q's reflection hides
// most of P's; the thesis's order (and its z) puts P's in front. The radical plane of P and Q cuts
// M (near its middle, z = -25.4): Q is in front from M's near half, where the overlap is seen.
inline Scene farther_centre_in_front_scene() {
  Scene s;
  s.camera.eye = {0, 2, 8};
  s.camera.look_at = {0, 0, -24};
  s.camera.fov_deg = 16;
  s.width = s.height = 256;
  s.max_depth = 1;
  s.spheres = {make_sphere("M", {0, -20, -25}, 20, {0.05, 0.05, 0.05}, 0.9),
               make_sphere("Q", {0, 3.2, -22}, 3, {0.9, 0.25, 0.1}, 0),
               make_sphere("P", {0, 2.5, -29}, 2.5, {0.1, 0.5, 0.95}, 0)};
  return s;
}

}  // namespace catoptric::test
