// Mesh trees (src/forest/mesh_tree.hpp): expansion checked by hand on a rectangle, malformed
// trees refused, and a CTM phong forest's meshes surviving the file within the stated
// fixed-point step.
#include <gtest/gtest.h>

#include "forest/file/forest_file.hpp"
#include "forest/file/forest_source_file.hpp"
#include "forest/forest_equality.hpp"
#include "forest/mesh_tree.hpp"
#include "forest/trapezoids.hpp"
#include "methods/ctm/ctm_build.hpp"
#include "methods/ctm/forest_convert.hpp"
#include "scene/scene_load.hpp"
#include "test_support.hpp"

namespace catoptric::forest {
namespace {

Bezier line(Point a, Point b) {
  return {{a, {a.x + (b.x - a.x) / 3, a.y + (b.y - a.y) / 3}, {a.x + 2 * (b.x - a.x) / 3, a.y + 2 * (b.y - a.y) / 3}, b}};
}

std::vector<Trapezoid> unit_rectangle() {
  Trapezoid t;
  t.x0 = 0, t.x1 = 2;
  t.bottom = {line({0, 0}, {2, 0})};
  t.top = {line({0, 1}, {2, 1})};
  return {t};
}

TEST(MeshTree, SplitInUThenVByHand) {
  const auto columns = mesh_columns(unit_rectangle());
  ASSERT_EQ(columns.size(), 1u);
  // Split in u; the left half is a leaf, the right half splits in v into two leaves.
  const std::vector<uint8_t> codes{1, 0, 2, 0, 0};
  // Vertices in first-meeting order: left leaf (0,0) (.5,0) (.5,1) (0,1); right-lower adds
  // (1,0) (1,.5) (.5,.5); right-upper adds (1,1).
  std::vector<Colour> colours;
  for (int k = 0; k < 8; ++k) colours.push_back({double(k), 0, 0});
  std::vector<CoonsPatch> out;
  std::string error;
  ASSERT_TRUE(expand_mesh_tree(columns, codes, colours, 100, out, &error)) << error;
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].edges[0].p[3].x, 1.0);  // u = 1/2 of x in [0, 2]
  EXPECT_EQ(out[0].corners[2].r, 2.0);
  EXPECT_EQ(out[1].edges[1].p[3].y, 0.5);  // right-lower leaf's top-right corner
  EXPECT_EQ(out[1].corners[0].r, 1.0);     // shares (.5, 0) with the left leaf
  EXPECT_EQ(out[1].corners[3].r, 6.0);
  EXPECT_EQ(out[2].corners[0].r, 6.0);     // (.5, .5) shared between the two right leaves
  EXPECT_EQ(out[2].corners[2].r, 7.0);
  EXPECT_EQ(out[2].corners[3].r, 2.0);     // (.5, 1) shared with the left leaf
}

TEST(MeshTree, MalformedTreesAreRefused) {
  const auto columns = mesh_columns(unit_rectangle());
  const std::vector<Colour> four(4), five(5), six(6);
  std::vector<CoonsPatch> out;
  std::string error;
  EXPECT_FALSE(expand_mesh_tree(columns, {3}, four, 100, out, &error));
  EXPECT_NE(error.find("code"), std::string::npos);
  EXPECT_FALSE(expand_mesh_tree(columns, {1, 0}, six, 100, out, &error));     // runs out
  EXPECT_FALSE(expand_mesh_tree(columns, {0, 0}, four, 100, out, &error));    // left over
  EXPECT_FALSE(expand_mesh_tree(columns, {0}, five, 100, out, &error));       // a spare colour
  EXPECT_FALSE(expand_mesh_tree(columns, {1, 0, 0}, five, 100, out, &error)); // one short
  EXPECT_FALSE(expand_mesh_tree(columns, {1, 0, 0}, six, 1, out, &error));    // over budget
  std::vector<uint8_t> deep(30, 1);
  deep.resize(61, 0);
  EXPECT_FALSE(expand_mesh_tree(columns, deep, std::vector<Colour>(62), 1000, out, &error));
  EXPECT_NE(error.find("deep"), std::string::npos);
  EXPECT_TRUE(expand_mesh_tree(columns, {1, 0, 0}, six, 100, out, &error)) << error;
}

TEST(MeshTree, CtmPhongMeshesSurviveTheFile) {
  const Scene scene = load_scene_file(test::source_path("samples/phong-pair.json")).scene;
  const Forest f = ctm_to_forest(scene, ctm_build(scene, CtmOptions{}));
  const Forest back = decode_forest(encode_forest(f), "phong.cpf");
  size_t pieces = 0;
  for (const Patch& p : f.subdivision) {
    ASSERT_FALSE(p.colour.tree.empty());
    pieces += p.colour.mesh.size();
  }
  EXPECT_GT(pieces, 100u);
  // Every field of every record: geometry bit for bit (the CTM's forest is on the file's grid
  // already; only the chains' storage order is the file's own), colours as float32, mesh-tree
  // vertex colours within the file's fixed-point step. A second trip changes nothing at all.
  test::expect_same_forest(f, back, {0, 1e-6, 0.5 / 4096 + 1e-12, false});
  test::expect_same_forest(back, decode_forest(encode_forest(back), "again.cpf"));
}

// Read compact (ForestSource::forest_compact: the vector drivers' read), a phong forest keeps
// only its mesh trees, and patch_mesh() gives back exactly the Coons patches the full read
// holds; the means, boxes and flat/phong kinds agree; and the whole forest asked for after the
// compact one is the full read itself.
TEST(MeshTree, CompactReadsExpandToTheFullReadsMeshes) {
  const Scene scene = load_scene_file(test::source_path("samples/phong-pair.json")).scene;
  const std::string dir = test::temp_dir(), path = dir + "/phong.cpf";
  write_forest_file(ctm_to_forest(scene, ctm_build(scene, CtmOptions{})), path);
  FileForestSource full_source(path, 1), compact_source(path, 2);
  const Forest& full = full_source.forest();
  const Forest& compact = compact_source.forest_compact();
  size_t compacted = 0, pieces = 0;
  std::vector<CoonsPatch> scratch;
  for (int view = 0; view < 2; ++view) {
    const std::vector<Patch>& a = view == 0 ? full.additive : full.subdivision;
    const std::vector<Patch>& b = view == 0 ? compact.additive : compact.subdivision;
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
      const ColourField &fa = a[i].colour, &fb = b[i].colour;
      EXPECT_FALSE(fa.compact());
      EXPECT_EQ(fb.compact(), !fa.tree.empty());
      EXPECT_EQ(fa.is_constant(), fb.is_constant());
      compacted += fb.compact();
      const Colour ma = mean_colour(fa), mb = mean_colour(fb);
      EXPECT_TRUE(ma.r == mb.r && ma.g == mb.g && ma.b == mb.b) << "patch " << i;
      EXPECT_TRUE(a[i].x_min == b[i].x_min && a[i].x_max == b[i].x_max && a[i].y_min == b[i].y_min &&
                  a[i].y_max == b[i].y_max);
      const std::vector<CoonsPatch>& mesh = patch_mesh(b[i], scratch);
      ASSERT_EQ(mesh.size(), fa.mesh.size()) << "patch " << i;
      pieces += mesh.size();
      for (size_t k = 0; k < mesh.size(); ++k)
        for (int e = 0; e < 4; ++e) {
          for (int j = 0; j < 4; ++j)
            EXPECT_TRUE(mesh[k].edges[e].p[j].x == fa.mesh[k].edges[e].p[j].x &&
                        mesh[k].edges[e].p[j].y == fa.mesh[k].edges[e].p[j].y);
          EXPECT_TRUE(mesh[k].corners[e].r == fa.mesh[k].corners[e].r &&
                      mesh[k].corners[e].g == fa.mesh[k].corners[e].g &&
                      mesh[k].corners[e].b == fa.mesh[k].corners[e].b);
        }
    }
  }
  EXPECT_GT(compacted, 5u);
  EXPECT_GT(pieces, 100u);
  test::expect_same_forest(full, compact_source.forest());
  test::run_shell("rm -rf '" + dir + "'");
}

}  // namespace
}  // namespace catoptric::forest
