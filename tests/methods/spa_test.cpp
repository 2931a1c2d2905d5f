// The scan-plane method (spa): its picture against the reference ray tracer with 16 x 16
// samples per pixel at 512 pixels (mean absolute difference at most 1/255 per channel, 99% of
// pixels within 4/255), rows streamed once each in order while nodes are still being activated,
// and an active set far smaller than the tree on a tall render.
#include <gtest/gtest.h>

#include "import/scene_or_structure.hpp"
#include "method_accuracy.hpp"
#include "methods/spa/spa.hpp"

namespace catoptric {
namespace {

using test::expect_bar;
using test::sample_scene;
using test::sized_request;

// 512 pixels, as CtmAccuracy: the references are rendered once per process (method_accuracy.hpp).
constexpr int kSize = 512;

ImageDiff spa(const std::string& key, const Scene& scene) {
  return test::method_against_rt(key, scene, kSize, render_spa, RenderRequest{});
}

TEST(SpaAccuracy, TwoSpheres) {
  expect_bar("spa two-spheres", spa("two-spheres", sample_scene("two-spheres")));
}
TEST(SpaAccuracy, FiveBalls) {
  expect_bar("spa five-balls", spa("five-balls", sample_scene("five-balls")));
}
// The molecule and the kaleidoscope: most of their reflections are under 4 output pixels, and
// what those reflect is traced along their mirror rays, 4 x 4 per pixel, instead of searched
// (docs/spa.md).
TEST(SpaAccuracy, MoleculeAndKaleidoscope) {
  expect_bar("molecule", spa("molecule", sample_scene("molecule")));
  expect_bar("kaleidoscope", spa("kaleidoscope", sample_scene("kaleidoscope")));
}
TEST(SpaAccuracy, Orthographic) {
  expect_bar("spa orthographic", spa("orthographic", sample_scene("orthographic")));
}
TEST(SpaAccuracy, PhongPair) {
  expect_bar("spa phong-pair", spa("phong-pair", sample_scene("phong-pair")));
}

// 3AL1 at depth 0 and 1, as MpaAccuracy.ImportedProtein: before 2026-12-23 spa took the phong
// field at each pixel's centre and made no limb estimates (95.1% and 93.9% of pixels within
// 4/255 at 400 px wide).
TEST(SpaAccuracy, ImportedProtein) {
  Scene scene = import::load_scene_or_structure(test::source_path("samples/3al1.pdb")).scene;
  ASSERT_EQ(scene.max_depth, 1);
  const ImageDiff d1 = spa("3al1", scene);
  expect_bar("spa 3al1 at depth 1", d1);
  // Every limb estimate kept (docs/spa.md): 99.86% measured at 512 x 326; 99.55% when they
  // were left out while the pixel budget had room.
  EXPECT_GE(d1.within_4, 0.997) << "spa 3al1 at depth 1: " << d1.summary();
  scene.max_depth = 0;
  expect_bar("spa 3al1 at depth 0", spa("3al1 at depth 0", scene));
}

TEST(SpaAccuracy, RandomScenes) {
  for (const auto& [name, scene] : test::accuracy_random_scenes())
    expect_bar("spa " + name, spa(name, scene));
}

TEST(SpaAccuracy, TiltedOrthographic) {
  expect_bar("spa tilted orthographic",
             spa("tilted orthographic", test::tilted_orthographic_scene()));
}

// Children of the nodes activated together are traced on worker threads and taken in node
// order: the picture is the same for any thread count.
TEST(SpaThreads, PictureDoesNotDependOnThreadCount) {
  const Scene scene = sample_scene("five-balls");
  RenderRequest one = sized_request(scene, 256), two = one;
  one.threads = 1;
  two.threads = 2;
  Image a(one.width, one.height), b(two.width, two.height);
  render_spa(scene, one, a);
  render_spa(scene, two, b);
  EXPECT_EQ(a.rgb, b.rgb);
}

// Records the bands as they arrive and, with each, how many nodes had been activated by then.
struct RecordingSink : RowSink {
  const SpaStats* stats = nullptr;
  int height = 0, next_row = 0;
  std::vector<int> seen;  // times each row arrived
  size_t activated_at_first = 0;
  void rows(int first_row, int count, const double*) override {
    EXPECT_EQ(first_row, next_row) << "rows out of order";
    if (next_row == 0) activated_at_first = stats->nodes_activated;
    for (int r = first_row; r < first_row + count; ++r) ++seen[r];
    next_row = first_row + count;
  }
};

TEST(SpaStream, RowsArriveOnceInOrderBeforeTheLastNodeIsActivated) {
  const Scene scene = sample_scene("five-balls");
  const RenderRequest req = sized_request(scene, 1024);
  SpaStats stats;
  RecordingSink sink;
  sink.stats = &stats;
  sink.height = req.height;
  sink.seen.assign(req.height, 0);
  render_spa_stats(scene, req, sink, stats);
  for (int r = 0; r < req.height; ++r) ASSERT_EQ(sink.seen[r], 1) << "row " << r;
  EXPECT_EQ(stats.rows_emitted, req.height);
  // Output starts before the page is computed: most nodes are activated after the first band.
  EXPECT_EQ(sink.activated_at_first, stats.activated_before_first_row);
  EXPECT_LT(sink.activated_at_first, stats.nodes_activated / 2);
  EXPECT_GT(stats.last_activation_row, req.height / 2);
  EXPECT_EQ(stats.nodes_retired, stats.nodes_activated);
  std::cout << "[ stream ] " << stats.nodes_activated << " nodes activated, "
            << sink.activated_at_first << " before the first row, the last at row "
            << stats.last_activation_row << "\n";
}

// A tall orthographic column of mirror balls: each row meets only a ball or two and their
// reflections, so the active set is a small part of the tree.
Scene column_scene(int balls) {
  Scene s;
  s.camera.projection = Projection::kOrthographic;
  s.camera.eye = {0, 0, 10};
  s.camera.height = 2.0 * balls;
  s.width = 128;
  s.height = 128 * balls;
  s.background = {0.05, 0.05, 0.1};
  s.max_depth = 3;
  for (int k = 0; k < balls; ++k) {
    Sphere b;
    b.name = "B" + std::to_string(k);
    b.center = {0.1 * (k % 2), 2.0 * k - balls + 1, -0.4 * (k % 3)};
    b.radius = 0.8;
    b.color = {0.2 + 0.1 * (k % 4), 0.3, 0.5 - 0.05 * (k % 5)};
    b.reflectance = 0.6;
    s.spheres.push_back(b);
  }
  return s;
}

TEST(SpaMemory, ActiveSetOfATallRenderIsFarBelowTheTree) {
  const Scene scene = column_scene(12);
  RenderRequest req;
  req.width = 256;
  req.height = 256 * 12;
  SpaStats stats;
  Image image(req.width, req.height);
  render_spa_stats(scene, req, image, stats);
  std::cout << "[ memory ] " << stats.nodes_created << " nodes, peak active "
            << stats.peak_active_nodes << " (" << stats.peak_active_vertices
            << " vertices), peak resident " << stats.peak_resident_nodes << " ("
            << stats.peak_resident_vertices << " vertices)\n";
  ASSERT_GT(stats.nodes_created, 40u);  // a real tree: every ball shows its neighbours, nested
  EXPECT_LT(stats.peak_active_nodes * 4, stats.nodes_created);
  EXPECT_LT(stats.peak_resident_nodes * 3, stats.nodes_created);
  EXPECT_EQ(stats.nodes_retired, stats.nodes_activated);
}

}  // namespace
}  // namespace catoptric
