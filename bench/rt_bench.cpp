// Reference ray tracer throughput: rays per second (eye plus mirror rays), single-threaded and
// on all cores, for the five-ball and molecule samples at depth 3.
//   build/catoptric_bench --benchmark_filter=RayTracer
#include <benchmark/benchmark.h>

#include <thread>

#include "methods/method.hpp"
#include "methods/rt/rt_method.hpp"
#include "methods/rt/raytrace.hpp"
#include "scene/scene_load.hpp"

namespace catoptric {
namespace {

// Counts the rays one 256 x 256 render casts, once, so the timed loop is not slowed by it.
long rays_per_frame(const Scene& scene, int size, int depth) {
  const RayTracer rt(scene, depth);
  const PixelGrid g(size, size * scene.height / scene.width, rt.camera().half_width(), rt.camera().half_height());
  long rays = 0;
  for (int j = 0; j < g.height; ++j)
    for (int i = 0; i < g.width; ++i) rt.trace(rt.camera().eye_ray(g.x_at(i), g.y_at(j)), &rays);
  return rays;
}

struct NullSink : RowSink {
  void rows(int, int, const double*) override {}
};

void BM_RayTracer(benchmark::State& state, const char* sample, int threads) {
  const Scene scene = load_scene_file(std::string(CATOPTRIC_SOURCE_DIR) + "/samples/" + sample).scene;
  const int size = 256;
  RenderRequest req;
  req.width = size;
  req.height = size * scene.height / scene.width;
  req.max_depth = 3;
  req.threads = threads;
  const long rays = rays_per_frame(scene, size, 3);
  NullSink sink;
  for (auto _ : state) render_raytrace(scene, req, sink);
  state.counters["rays/s"] = benchmark::Counter(double(rays), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["rays/pixel"] = double(rays) / (double(req.width) * req.height);
  state.counters["threads"] = threads == 0 ? std::thread::hardware_concurrency() : threads;
}

BENCHMARK_CAPTURE(BM_RayTracer, five_balls_1_thread, "five-balls.json", 1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_RayTracer, five_balls_all_cores, "five-balls.json", 0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_RayTracer, molecule_1_thread, "molecule.json", 1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_RayTracer, molecule_all_cores, "molecule.json", 0)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace catoptric

BENCHMARK_MAIN();
