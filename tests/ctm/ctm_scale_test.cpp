// The forest does not depend on the scene's scale: the same scene in units a million times
// smaller or larger (every centre, radius and the eye scaled about the origin) is the same
// picture, so it must give the same reflections, each the same region. Until 2026-12-25 the
// reflection outline's level function mixed a world distance (the gap to the reflected sphere)
// with image-plane ones (how far the ray misses the chain's mirrors) in one max: at a scale of
// 1e6 five-balls had three regions the smooth walk could not follow (traced on the lattice
// instead), and the kaleidoscope 2 422 nodes instead of 2 474 (docs/stability.md, "Scale").
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "methods/ctm/ctm_build.hpp"
#include "scene/camera.hpp"
#include "scene/scene_load.hpp"
#include "test_support.hpp"

namespace catoptric {
namespace {

Scene scaled(Scene s, double k) {
  for (Sphere& sp : s.spheres) sp.center *= k, sp.radius *= k;
  s.camera.eye *= k;
  s.camera.look_at *= k;
  s.camera.height *= k;  // orthographic only
  return s;
}

struct Built {
  std::vector<std::vector<int>> strings;  // sorted
  std::vector<double> areas;              // in the same order, over the image's area
  size_t lattice = 0;
};

Built build(const Scene& s) {
  const CtmResult r = ctm_build(s, CtmOptions{});
  const Camera cam(s);  // an orthographic image plane scales with the scene
  const double image = 4 * cam.half_width() * cam.half_height();
  std::vector<std::pair<std::vector<int>, double>> nodes;
  for (const CtmNode& n : r.nodes) nodes.push_back({n.string, n.visible.area() / image});
  std::sort(nodes.begin(), nodes.end());
  Built b;
  for (const auto& [string, area] : nodes) b.strings.push_back(string), b.areas.push_back(area);
  for (const CtmLevelStats& l : r.levels) b.lattice += l.lattice;
  return b;
}

TEST(CtmScale, TheForestDoesNotDependOnTheScenesScale) {
  for (const char* name : {"five-balls", "kaleidoscope", "orthographic"}) {
    const Scene base =
        load_scene_file(test::source_path(std::string("samples/") + name + ".json")).scene;
    const Built one = build(base);
    for (double k : {1e-6, 1e6}) {
      const Built other = build(scaled(base, k));
      ASSERT_EQ(other.strings, one.strings) << name << " at a scale of " << k;
      EXPECT_EQ(other.lattice, one.lattice) << name << " at a scale of " << k;
      // The regions: the same to far within the tolerance (rounding in world units differs).
      for (size_t i = 0; i < one.areas.size(); ++i)
        EXPECT_NEAR(other.areas[i], one.areas[i], 1e-6 * std::max(one.areas[i], 1e-6))
            << name << " at a scale of " << k << ", node " << i;
    }
  }
}

}  // namespace
}  // namespace catoptric
