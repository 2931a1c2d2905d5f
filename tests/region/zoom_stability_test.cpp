// Issue 12's stability family: every region method (ctm, mpa, mzm at 4 x 4, spa) at its default
// settings against rt --spp 16 on zoomed views and on tight clusters at depth 8. A method that
// misses the bar on any case fails, and every failing case is named.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "methods/method.hpp"
#include "methods/rt/rt_method.hpp"
#include "raster/image_compare.hpp"
#include "region/zoom_family.hpp"
#include "scene/scene_load.hpp"
#include "test_support.hpp"

namespace catoptric::test {
namespace {

// 128 pixels: at 48 the edge pixels of a zoomed view are several percent of the picture, and
// rt --spp 16's own sampling error on a high-contrast edge (up to about 4/255) alone misses
// the bar's 99% there.
constexpr int kSize = 128;
constexpr int kCount = 200, kShards = 4;

std::vector<FamilyCase> base_scenes() {
  std::vector<FamilyCase> out;
  for (const char* name : {"two-spheres", "five-balls", "orthographic", "kaleidoscope", "phong-pair"})
    out.push_back({name, load_scene_file(source_path(std::string("samples/") + name + ".json")).scene});
  const int configs[][2] = {{3, 1}, {5, 3}, {7, 2}, {9, 4}, {4, 8}, {6, 5}};
  for (int k = 0; k < 6; ++k) {
    RandomSceneOptions opt;
    opt.spheres = configs[k][0];
    opt.max_depth = configs[k][1];
    opt.orthographic = k == 2;
    out.push_back({"random " + std::to_string(k), random_scene(700 + k, opt)});
  }
  return out;
}

struct Outcome {
  int cases = 0;
  std::vector<std::string> misses;
};

void run_family(const std::vector<FamilyCase>& cases, Outcome (&outcome)[4]) {
  const char* methods[4] = {"ctm", "mpa", "mzm", "spa"};
  for (const FamilyCase& c : cases) {
    RenderRequest ref;
    ref.width = ref.height = kSize;
    ref.spp = 16;
    Image reference(kSize, kSize);
    render_raytrace(c.scene, ref, reference);
    for (int m = 0; m < 4; ++m) {
      RenderRequest req;
      req.width = req.height = kSize;
      req.spp = std::string(methods[m]) == "mzm" ? 4 : 1;
      Image img(kSize, kSize);
      find_render_method(methods[m])->render(c.scene, req, img);
      const ImageDiff d = compare_images(img, reference);
      ++outcome[m].cases;
      if (!d.meets_bar()) {
        outcome[m].misses.push_back(c.name + ": " + d.summary());
        // CATOPTRIC_FAMILY_DUMP=DIR keeps the scenes that miss, to look at (catoptric accuracy --diff).
        if (const char* dir = getenv("CATOPTRIC_FAMILY_DUMP"))
          write_file(std::string(dir) + "/" + methods[m] + "-" + std::to_string(outcome[m].misses.size()) + ".json",
                     scene_to_json(c.scene));
      }
    }
  }
  for (int m = 0; m < 4; ++m) {
    std::printf("[ family ] %s: %d of %d cases meet the bar\n", methods[m],
                outcome[m].cases - int(outcome[m].misses.size()), outcome[m].cases);
    for (const std::string& s : outcome[m].misses) std::printf("[ family ]   %s misses: %s\n", methods[m], s.c_str());
    EXPECT_TRUE(outcome[m].misses.empty()) << methods[m] << " missed the bar on " << outcome[m].misses.size()
                                           << " cases (listed above)";
  }
}

// 200 views in four shards of 50 (ctest runs them side by side).
class ZoomFamily : public ::testing::TestWithParam<int> {};

TEST_P(ZoomFamily, ViewsMeetTheBarInEveryRegionMethod) {
  const std::vector<FamilyCase> all = zoom_family(base_scenes(), kCount, 12, kSize);
  ASSERT_EQ(all.size(), size_t(kCount));
  const int shard = GetParam();
  const std::vector<FamilyCase> cases(all.begin() + shard * kCount / kShards, all.begin() + (shard + 1) * kCount / kShards);
  Outcome outcome[4];
  run_family(cases, outcome);
}
INSTANTIATE_TEST_SUITE_P(StabilityFamily, ZoomFamily, ::testing::Range(0, kShards));

TEST(StabilityFamily, TightClustersAtDepthEightMeetTheBar) {
  std::vector<FamilyCase> cases;
  for (int k = 0; k < 10; ++k) {
    const double gap = 0.01 + 0.04 * k / 9;  // 1% .. 5% of the radius
    char name[64];
    std::snprintf(name, sizeof name, "cluster, gap %.3f, view %d", gap, k);
    cases.push_back({name, tight_cluster(gap, 90 + k, 200)});
  }
  Outcome outcome[4];
  const char* methods[4] = {"ctm", "mpa", "mzm", "spa"};
  for (const FamilyCase& c : cases) {
    RenderRequest ref;
    ref.width = ref.height = 200;
    ref.spp = 16;
    Image reference(200, 200);
    render_raytrace(c.scene, ref, reference);
    for (int m = 0; m < 4; ++m) {
      RenderRequest req;
      req.width = req.height = 200;
      req.spp = std::string(methods[m]) == "mzm" ? 4 : 1;
      Image img(200, 200);
      find_render_method(methods[m])->render(c.scene, req, img);
      const ImageDiff d = compare_images(img, reference);
      ++outcome[m].cases;
      if (!d.meets_bar()) outcome[m].misses.push_back(c.name + ": " + d.summary());
      std::printf("[ cluster ] %s %s: %s\n", methods[m], c.name.c_str(), d.summary().c_str());
    }
  }
  for (int m = 0; m < 4; ++m)
    EXPECT_TRUE(outcome[m].misses.empty()) << methods[m] << " missed the bar on " << outcome[m].misses.size() << " clusters";
}

}  // namespace
}  // namespace catoptric::test
