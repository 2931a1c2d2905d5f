// A CTM forest through the .cpf file and back: structure, statistics and geometry survive.
#include <gtest/gtest.h>

#include "ctm/ctm_build.hpp"
#include "ctm/forest_convert.hpp"
#include "forest/forest_file.hpp"
#include "scene/scene_load.hpp"
#include "test_support.hpp"

namespace catoptric {
namespace {

TEST(CtmForestFile, RoundTripKeepsNodesStatisticsAndPatches) {
  const Scene s = load_scene_file(test::source_path("samples/two-spheres.json")).scene;
  const CtmResult ctm = ctm_build(s, CtmOptions{});
  const forest::Forest f = ctm_to_forest(s, ctm);
  forest::ForestFileReader reader(forest::memory_bytes(forest::encode_forest(f)), "mem.cpf");
  const forest::Forest g = reader.read_all();
  ASSERT_EQ(g.nodes.size(), ctm.nodes.size());
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    EXPECT_EQ(g.node_name(uint32_t(i)), f.node_name(uint32_t(i)));
    EXPECT_EQ(g.nodes[i].parent, ctm.nodes[i].parent);
  }
  ASSERT_EQ(g.build_stats.size(), ctm.levels.size());
  for (size_t l = 0; l < ctm.levels.size(); ++l) {
    EXPECT_EQ(g.build_stats[l].possible, ctm.levels[l].possible);
    EXPECT_EQ(g.build_stats[l].built, ctm.levels[l].built);
    EXPECT_EQ(g.build_stats[l].pruned_area, ctm.levels[l].pruned_area);
  }
  // Level 0 of two spheres: both possible, both built.
  EXPECT_EQ(g.build_stats[0].possible, 2u);
  EXPECT_EQ(g.build_stats[0].built, 2u);
  ASSERT_EQ(g.subdivision.size(), f.subdivision.size());
  for (size_t i = 0; i < g.subdivision.size(); ++i) {
    EXPECT_EQ(g.subdivision[i].boundary.size(), f.subdivision[i].boundary.size());
    EXPECT_EQ(g.subdivision[i].trapezoids.size(), f.subdivision[i].trapezoids.size());
  }
}

}  // namespace
}  // namespace catoptric
