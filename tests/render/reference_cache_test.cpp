// The on-disk reference cache (tests/reference_cache.hpp): the picture it hands back is the one
// rt renders, it is keyed by the scene's content (not by a name), and its hash is FNV-1a.
#include <gtest/gtest.h>

#include <filesystem>

#include "methods/rt/rt_method.hpp"
#include "reference_cache.hpp"
#include "scene/scene_load.hpp"
#include "test_support.hpp"

namespace catoptric {
namespace {

TEST(ReferenceCache, HashIsFnv1a64) {
  // Published FNV-1a 64-bit values.
  EXPECT_EQ(test::stable_hash(""), "cbf29ce484222325");
  EXPECT_EQ(test::stable_hash("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(test::stable_hash("foobar"), "85944171f73967e8");
}

TEST(ReferenceCache, ServesRtsPictureKeyedByTheScene) {
  Scene s = load_scene_file(test::source_path("samples/two-spheres.json")).scene;
  RenderRequest req;
  req.width = 40, req.height = 30, req.spp = 2;
  Image direct(40, 30);
  render_raytrace(s, req, direct);
  const Image& cached = test::rt_reference(s, req);
  EXPECT_EQ(cached.rgb, direct.rgb);
  EXPECT_EQ(&test::rt_reference(s, req), &cached);  // in memory after the first call
  // A file in the cache folder holds it.
  size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(CATOPTRIC_TEST_CACHE_DIR))
    files += e.path().extension() == ".ref";
  EXPECT_GE(files, 1u);
  // Another colour is another picture, though nothing else changed.
  s.spheres[0].color.x *= 0.5;
  const Image& other = test::rt_reference(s, req);
  EXPECT_NE(other.rgb, cached.rgb);
  Image again(40, 30);
  render_raytrace(s, req, again);
  EXPECT_EQ(other.rgb, again.rgb);
}

}  // namespace
}  // namespace catoptric
