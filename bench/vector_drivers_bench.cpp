// Output sizes and speed of the vector drivers against the PNG driver at 2048 x 2048 (hpgl:
// A4 landscape, its resolution is the plotter unit), on the
// test fixtures and on the samples (forests from the CTM at a quarter-pixel tolerance for
// 2048 rows). Counters: bytes of the file; for hpgl also pen-up travel before/after ordering
// (plotter units). docs/driver-sizes.md is this output:
//   build/catoptric_bench --benchmark_filter=VectorDriver --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>
#include <sys/stat.h>

#include <cstdio>
#include <map>
#include <string>

#include "methods/ctm/ctm_build.hpp"
#include "methods/ctm/forest_convert.hpp"
#include "registry/driver_registry.hpp"
#include "fixtures/forest_fixtures.hpp"
#include "forest/memory_forest_source.hpp"
#include "hpgl/driver_hpgl.hpp"
#include "io/output_file.hpp"
#include "scene/camera.hpp"
#include "scene/scene_load.hpp"

namespace catoptric {
namespace {

constexpr int kSize = 2048;

// Forests are built once per process (the CTM is not what is measured here).
const forest::Forest& forest_named(const std::string& name) {
  static std::map<std::string, forest::Forest> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  forest::Forest f;
  if (name == "fixture-discs") {
    f = fixtures::fixture_discs();
  } else if (name == "fixture-phong") {
    f = fixtures::fixture_phong();
  } else if (name == "fixture-many256") {
    f = fixtures::fixture_many(256);
  } else {
    const Scene scene =
        load_scene_file(std::string(CATOPTRIC_SOURCE_DIR) + "/samples/" + name + ".json").scene;
    CtmOptions o;
    // A quarter of a 2048-row pixel of the image plane (2h high); ctm_build's default would
    // use the scene's own rows.
    o.tol = 0.25 * 2 * Camera(scene).half_height() / kSize;
    f = ctm_to_forest(scene, ctm_build(scene, o));
  }
  return cache.emplace(name, std::move(f)).first->second;
}

void BM_VectorDriver(benchmark::State& state, const char* forest_name, const char* driver,
                     bool hatch) {
  const forest::Forest& f = forest_named(forest_name);
  const drivers::DriverInfo* info = drivers::find_driver(driver);
  if (!info) {
    state.SkipWithError("driver not registered");
    return;
  }
  drivers::DriverOptions o;
  // Plotters draw on a page (A4 landscape), everything else on a 2048 x 2048 device.
  if (std::string(driver) != "hpgl") o.width_px = o.height_px = kSize;
  o.hatch = hatch;
  const std::string path = std::string("/tmp/catoptric-bench-") + forest_name + "." + driver +
                           (hatch ? ".hatch" : "") + ".out";
  for (auto _ : state) {
    forest::MemoryForestSource source(f);
    OutputFile out(path);
    info->draw(source, o, out);
    out.commit();
  }
  struct stat st {};
  ::stat(path.c_str(), &st);
  state.counters["bytes"] = double(st.st_size);
  state.counters["patches"] = double(f.subdivision.size());
  size_t mesh = 0;
  for (const forest::Patch& p : f.subdivision) mesh += p.colour.mesh.size();
  state.counters["coons"] = double(mesh);
  if (std::string(driver) == "hpgl") {
    drivers::HpglPlan plan;
    drivers::hpgl_text(f, o, &plan);
    state.counters["travel_before"] = plan.travel_before;
    state.counters["travel_after"] = plan.travel_after;
  }
  std::remove(path.c_str());
}

void register_all() {
  static const char* forests[] = {"fixture-discs", "fixture-phong", "fixture-many256",
                                  "two-spheres",   "five-balls",    "phong-pair"};
  static const char* driver_names[] = {"png", "pdf", "pdf-haru", "svg", "hpgl"};
  for (const char* fname : forests) {
    for (const char* d : driver_names)
      benchmark::RegisterBenchmark((std::string("VectorDriver/") + fname + "/" + d).c_str(),
                                   BM_VectorDriver, fname, d, false)
          ->Iterations(1)
          ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((std::string("VectorDriver/") + fname + "/hpgl-hatch").c_str(),
                                 BM_VectorDriver, fname, "hpgl", true)
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond);
  }
}

const int registered = (register_all(), 0);

}  // namespace
}  // namespace catoptric
