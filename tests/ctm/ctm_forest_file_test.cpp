// A CTM forest through the .cpf file and back: structure, statistics and geometry survive.
#include <gtest/gtest.h>

#include "forest/file/forest_file.hpp"
#include "forest/file/forest_source_file.hpp"
#include "forest/forest_equality.hpp"
#include "methods/ctm/ctm_build.hpp"
#include "methods/ctm/forest_convert.hpp"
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
  // And every other field of every record (the chains in the file's own order).
  test::expect_same_forest(f, g, {0, 1e-6, 0, false});
}

// Flat subdivision colours are stored as derived from the additive tree (kind 3): read back,
// every cell shows the CTM's own summed colour (chain_sum + escape, computed by the CTM from
// the scene, not from the forest), and the file has no colour in any SUBP record.
TEST(CtmForestFile, DerivedCellColoursAreTheCtmsSummedColours) {
  const Scene s = load_scene_file(test::source_path("samples/five-balls.json")).scene;
  const CtmResult ctm = ctm_build(s, CtmOptions{});
  const forest::Forest f = ctm_to_forest(s, ctm);
  const std::string bytes = forest::encode_forest(f);
  forest::Forest g = forest::decode_forest(bytes, "mem.cpf");
  ASSERT_EQ(g.subdivision.size(), f.subdivision.size());
  for (const forest::Patch& p : g.subdivision) {
    const Rgb& want = ctm.cell_colour[p.node];
    EXPECT_NEAR(p.colour.constant.r, want.x, 1e-6) << g.node_name(p.node);
    EXPECT_NEAR(p.colour.constant.g, want.y, 1e-6);
    EXPECT_NEAR(p.colour.constant.b, want.z, 1e-6);
  }
  // The same forest with every cell colour nudged cannot be derived: it must then cost one
  // colour32 (12 bytes) per cell more, and read back as written.
  forest::Forest h = f;
  for (forest::Patch& p : h.subdivision) p.colour.constant.r += 1.0 / 64;
  const std::string explicit_bytes = forest::encode_forest(h);
  EXPECT_GT(explicit_bytes.size(), bytes.size() + h.subdivision.size());
  const forest::Forest back = forest::decode_forest(explicit_bytes, "mem.cpf");
  for (size_t i = 0; i < back.subdivision.size(); ++i)
    EXPECT_NEAR(back.subdivision[i].colour.constant.r, h.subdivision[i].colour.constant.r, 1e-6);
}

// A scanline driver reads the same derived colours band by band as a full read gives.
TEST(CtmForestFile, StreamedBandsCarryTheDerivedColours) {
  const Scene s = load_scene_file(test::source_path("samples/five-balls.json")).scene;
  const forest::Forest f = ctm_to_forest(s, ctm_build(s, CtmOptions{}));
  const std::string bytes = forest::encode_forest(f);
  const forest::Forest all = forest::decode_forest(bytes, "mem.cpf");
  forest::FileForestSource src(forest::memory_bytes(bytes), "mem.cpf");
  const double h = all.camera.half_height, step = h / 16;
  size_t checked = 0;
  for (double y_hi = h; y_hi > -h; y_hi -= step) {
    std::vector<forest::Patch> band;
    src.subdivision_band(y_hi - step, y_hi, band);
    for (const forest::Patch& p : band) {
      bool found = false;
      for (const forest::Patch& q : all.subdivision)
        if (q.node == p.node && q.y_max == p.y_max && q.x_min == p.x_min) {
          EXPECT_EQ(q.colour.constant.r, p.colour.constant.r);
          EXPECT_EQ(q.colour.constant.g, p.colour.constant.g);
          EXPECT_EQ(q.colour.constant.b, p.colour.constant.b);
          found = true;
        }
      EXPECT_TRUE(found);
      ++checked;
    }
  }
  EXPECT_GE(checked, all.subdivision.size());
}

}  // namespace
}  // namespace catoptric
