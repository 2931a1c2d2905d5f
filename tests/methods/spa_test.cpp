// The scan-plane method (spa): its picture against the reference ray tracer with 16 x 16
// samples per pixel at 512 pixels (mean absolute difference at most 1/255 per channel, 99% of
// pixels within 4/255), rows streamed once each in order while nodes are still being activated,
// and an active set far smaller than the tree on a tall render.
#include <gtest/gtest.h>

#include <chrono>

#include "methods/spa.hpp"
#include "render/image_compare.hpp"
#include "render/methods.hpp"
#include "scene/random_scene.hpp"
#include "scene/scene_load.hpp"
#include "test_support.hpp"

namespace catoptric {
namespace {

RenderRequest request_at(const Scene& scene, int size) {
  RenderRequest req;
  req.width = scene.width >= scene.height ? size : size * scene.width / scene.height;
  req.height = scene.width >= scene.height ? size * scene.height / scene.width : size;
  return req;
}

ImageDiff spa_against_rt(const Scene& scene, int size) {
  const RenderRequest req = request_at(scene, size);
  Image reference(req.width, req.height), spa(req.width, req.height);
  RenderRequest ref = req;
  ref.spp = 16;
  const auto t0 = std::chrono::steady_clock::now();
  render_raytrace(scene, ref, reference);
  const auto t1 = std::chrono::steady_clock::now();
  render_spa(scene, req, spa);
  const auto t2 = std::chrono::steady_clock::now();
  std::cout << "[ time ] rt --spp 16 " << std::chrono::duration<double>(t1 - t0).count() << " s, spa "
            << std::chrono::duration<double>(t2 - t1).count() << " s\n";
  return compare_images(spa, reference);
}

void expect_bar(const std::string& name, const ImageDiff& d) {
  EXPECT_LE(d.mean_abs, 1.0 / 255) << name << ": " << d.summary();
  EXPECT_GE(d.within_4, 0.99) << name << ": " << d.summary();
  std::cout << "[ accuracy ] spa " << name << ": " << d.summary() << "\n";
}

Scene sample(const char* name) {
  return load_scene_file(test::source_path(std::string("samples/") + name)).scene;
}

TEST(SpaAccuracy, TwoSpheres) {
  expect_bar("two-spheres", spa_against_rt(sample("two-spheres.json"), 512));
}
TEST(SpaAccuracy, FiveBalls) {
  expect_bar("five-balls", spa_against_rt(sample("five-balls.json"), 512));
}
TEST(SpaAccuracy, Orthographic) {
  expect_bar("orthographic", spa_against_rt(sample("orthographic.json"), 512));
}
TEST(SpaAccuracy, PhongPair) {
  expect_bar("phong-pair", spa_against_rt(sample("phong-pair.json"), 512));
}

TEST(SpaAccuracy, RandomScenes) {
  // The CTM's set (CtmAccuracy.RandomScenes): 2..12 spheres at depths 1..4.
  const int configs[][2] = {{2, 1}, {3, 4}, {5, 2}, {7, 3}, {12, 1}, {4, 3}};
  for (int k = 0; k < 6; ++k) {
    RandomSceneOptions opt;
    opt.spheres = configs[k][0];
    opt.max_depth = configs[k][1];
    const Scene s = random_scene(1000 + k, opt);
    expect_bar("random " + std::to_string(k) + " (" + std::to_string(s.spheres.size()) +
                   " spheres, depth " + std::to_string(opt.max_depth) + ")",
               spa_against_rt(s, 512));
  }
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
  const Scene scene = sample("five-balls.json");
  const RenderRequest req = request_at(scene, 1024);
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
