// Issue 12's stability family: every region method (ctm, mpa, mzm at 4 x 4, spa) at its default
// settings against rt --spp 16 on zoomed views and on tight clusters at depth 8. A method that
// misses the bar on a case fails, and every failing case is named; the misses issue 12 leaves
// open are listed by name below.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "core/error.hpp"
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

// Misses that issue 12 leaves open: none since 2026-12-23. A miss fails; a case listed here
// fails once it meets the bar (then strike it). The last one, the CTM on a zoom of kaleidoscope
// (`kaleidoscope, contour at (-0.0338, 0.0508), zoom 0.085`, 98.62% of pixels within 4/255 at
// 128 px), meets it since the default tolerance stops growing below 256 rows (99.85%;
// quarter_pixel_tol, docs/stability.md). The CTM's three cluster views (5, 6 and 9) meet the
// bar since 2026-12-18 (the limb estimates, docs/ctm.md, and the raster's phong coverage taken
// from the boundary, docs/drivers.md), and so does mzm's cluster view 6 (98.98% before; its
// small reflections are traced along their mirror rays since, docs/mzm.md).
const std::set<std::string> kKnownMisses[4] = {{}, {}, {}, {}};

struct Outcome {
  int cases = 0;
  std::vector<std::string> misses, known;
};

constexpr const char* kMethods[4] = {"ctm", "mpa", "mzm", "spa"};

// CATOPTRIC_FAMILY_DUMP=DIR keeps the scenes that miss, known misses too, to look at
// (catoptric accuracy --diff).
void dump(const FamilyCase& c, const char* method) {
  const char* dir = getenv("CATOPTRIC_FAMILY_DUMP");
  if (!dir) return;
  std::string file = c.name;
  for (char& ch : file)
    if (!isalnum(static_cast<unsigned char>(ch))) ch = '_';
  write_file(std::string(dir) + "/" + method + "-" + file + ".json", scene_to_json(c.scene));
}

// One case through the four methods, mzm at 4 x 4 with its default adaptive anti-aliasing.
// (Until 2026-12-23 mzm's misses where rt at the same 4 x 4 missed too were kept apart as the
// point sampling's; since mzm refines the pixels whose samples disagree, every miss fails.)
void run_case(const FamilyCase& c, int size, Outcome (&outcome)[4]) {
  RenderRequest ref;
  ref.width = ref.height = size;
  ref.spp = 16;
  Image reference(size, size);
  render_raytrace(c.scene, ref, reference);
  for (int m = 0; m < 4; ++m) {
    RenderRequest req;
    req.width = req.height = size;
    req.spp = std::string(kMethods[m]) == "mzm" ? 4 : 1;
    Image img(size, size);
    try {
      find_render_method(kMethods[m])->render(c.scene, req, img);
    } catch (const UncertifiedError& e) {
      // A region the method could not certify: a miss however the picture would have come out.
      ++outcome[m].cases;
      outcome[m].misses.push_back(c.name + ": " + e.what());
      dump(c, kMethods[m]);
      continue;
    }
    const ImageDiff d = compare_images(img, reference);
    ++outcome[m].cases;
    if (d.meets_bar()) {
      EXPECT_EQ(kKnownMisses[m].count(c.name), 0u) << kMethods[m] << " now meets the bar on " << c.name
                                                   << ": strike it from kKnownMisses";
      continue;
    }
    const std::string line = c.name + ": " + d.summary();
    dump(c, kMethods[m]);
    if (kKnownMisses[m].count(c.name)) {
      outcome[m].known.push_back(line);
      continue;
    }
    outcome[m].misses.push_back(line);
  }
}

void report(const char* what, const Outcome (&outcome)[4]) {
  for (int m = 0; m < 4; ++m) {
    const Outcome& o = outcome[m];
    std::printf("[ %s ] %s: %d of %d cases meet the bar (%zu known misses)\n", what, kMethods[m],
                o.cases - int(o.misses.size() + o.known.size()), o.cases, o.known.size());
    for (const std::string& s : o.known) std::printf("[ %s ]   %s known miss: %s\n", what, kMethods[m], s.c_str());
    for (const std::string& s : o.misses) std::printf("[ %s ]   %s misses: %s\n", what, kMethods[m], s.c_str());
    EXPECT_TRUE(o.misses.empty()) << kMethods[m] << " missed the bar on " << o.misses.size()
                                  << " cases (listed above)";
  }
}

// 200 views in four shards of 50 (ctest runs them side by side).
class ZoomFamily : public ::testing::TestWithParam<int> {};

TEST_P(ZoomFamily, ViewsMeetTheBarInEveryRegionMethod) {
  // CATOPTRIC_FAMILY_SEED=N draws another family of views (the suite's is seed 12), to check
  // that what holds on the suite's views is not particular to them (docs/stability.md).
  const std::vector<FamilyCase> all =
      zoom_family(base_scenes(), kCount, seed_from_env("CATOPTRIC_FAMILY_SEED", 12), kSize);
  ASSERT_EQ(all.size(), size_t(kCount));
  const int shard = GetParam();
  Outcome outcome[4];
  for (int k = shard * kCount / kShards; k < (shard + 1) * kCount / kShards; ++k) run_case(all[k], kSize, outcome);
  report("family", outcome);
}
INSTANTIATE_TEST_SUITE_P(StabilityFamily, ZoomFamily, ::testing::Range(0, kShards));

// The one miss of thirteen fresh families (CATOPTRIC_FAMILY_SEED, docs/stability.md): a zoom onto
// the kaleidoscope's deep bands, where mpa and spa had 98.98% and 99.00% of pixels within 4/255
// (rt --spp 4 97.7%): what the small reflections' mirrors reflect was the mean of 4 x 4 mirror
// rays per pixel; it is refined to 16 x 16 where they differ (kPixelMeanRefineSpread).
TEST(ZoomFamilyCases, AFreshFamilysKaleidoscopeBandsMeetTheBar) {
  const std::string name = "kaleidoscope, contour at (-0.0375, 0.0174), zoom 0.11";
  const std::vector<FamilyCase> all = zoom_family(base_scenes(), kCount, 202, kSize);
  const auto it =
      std::find_if(all.begin(), all.end(), [&](const FamilyCase& c) { return c.name == name; });
  ASSERT_NE(it, all.end()) << name;
  Outcome outcome[4];
  run_case(*it, kSize, outcome);
  report("fresh", outcome);
}

// Ten clusters, gaps 1% to 5% of the radius, in two shards of five.
class ClusterFamily : public ::testing::TestWithParam<int> {};

TEST_P(ClusterFamily, TightClustersAtDepthEightMeetTheBar) {
  Outcome outcome[4];
  for (int k = 5 * GetParam(); k < 5 * GetParam() + 5; ++k) {
    const double gap = 0.01 + 0.04 * k / 9;  // 1% .. 5% of the radius
    char name[64];
    std::snprintf(name, sizeof name, "cluster, gap %.3f, view %d", gap, k);
    // As above; the suite's clusters are 90 + k.
    run_case({name, tight_cluster(gap, seed_from_env("CATOPTRIC_FAMILY_SEED", 90) + k, 200)}, 200,
             outcome);
  }
  report("cluster", outcome);
}
INSTANTIATE_TEST_SUITE_P(StabilityFamily, ClusterFamily, ::testing::Range(0, 2));

}  // namespace
}  // namespace catoptric::test
