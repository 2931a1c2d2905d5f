// CTM against the reference ray tracer on the five-ball sample, in one run so the ratios are
// fair:
//   build/catoptric_bench --benchmark_filter='Ctm|RtAntialiased'
// - BM_CtmBuild: the forest alone (independent of the output resolution);
// - BM_CtmRender/N: build plus exact area-coverage rasterisation at N x N;
// - BM_RtAntialiased/N: rt with 4 x 4 samples per pixel at N x N.
// - BM_CtmRenderSceneTol/4096: the forest at the scene's default tolerance, drawn at 4096;
// - BM_Ratio/N: rt time over CTM time at N, from the two runs above (printed as counters).
// The CTM is built at a quarter output pixel (--tol), so both sides meet the accuracy bar at N.
// At 4096 and 8192 the ray tracer takes minutes; they run once (Iterations(1)).
#include <benchmark/benchmark.h>

#include <chrono>
#include <map>
#include <string>

#include "methods/ctm/ctm_build.hpp"
#include "methods/ctm/ctm_render.hpp"
#include "methods/method.hpp"
#include "methods/rt/rt_method.hpp"
#include "scene/camera.hpp"
#include "scene/scene_load.hpp"

namespace catoptric {
namespace {

struct NullSink : RowSink {
  void rows(int, int, const double*) override {}
};

const Scene& five_balls() {
  static const Scene s = load_scene_file(std::string(CATOPTRIC_SOURCE_DIR) + "/samples/five-balls.json").scene;
  return s;
}

void BM_CtmBuild(benchmark::State& state) {
  size_t nodes = 0;
  for (auto _ : state) nodes = ctm_build(five_balls(), CtmOptions{}).nodes.size();
  state.counters["nodes"] = double(nodes);
}

std::map<std::pair<std::string, int>, double>& seconds() {
  static std::map<std::pair<std::string, int>, double> s;
  return s;
}

template <class F>
void timed(benchmark::State& state, const char* name, F&& run) {
  double total = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    run();
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  seconds()[{name, int(state.range(0))}] = total / double(state.iterations());
}

void BM_CtmRender(benchmark::State& state) {
  RenderRequest req;
  req.width = req.height = int(state.range(0));
  CtmOptions opt;
  opt.tol = 0.25 * 2 * Camera(five_balls()).half_height() / req.height;  // a quarter output pixel
  NullSink sink;
  timed(state, "ctm", [&] { render_ctm(five_balls(), req, opt, sink); });
  state.counters["Mpixel/s"] = benchmark::Counter(double(req.width) * req.height / 1e6, benchmark::Counter::kIsIterationInvariantRate);
}

// The CTM at the scene's own default tolerance (a quarter pixel of its 512-row image), drawn at
// N: the forest a user builds once and draws at any size.
void BM_CtmRenderSceneTol(benchmark::State& state) {
  RenderRequest req;
  req.width = req.height = int(state.range(0));
  NullSink sink;
  timed(state, "ctm_scene_tol", [&] { render_ctm(five_balls(), req, CtmOptions{}, sink); });
}

void BM_RtAntialiased(benchmark::State& state) {
  RenderRequest req;
  req.width = req.height = int(state.range(0));
  req.spp = 4;
  NullSink sink;
  timed(state, "rt", [&] { render_raytrace(five_balls(), req, sink); });
  state.counters["Mpixel/s"] = benchmark::Counter(double(req.width) * req.height / 1e6, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Ratio(benchmark::State& state) {
  const int n = int(state.range(0));
  for (auto _ : state) {
  }
  const auto& s = seconds();
  auto rt = s.find({"rt", n}), ctm = s.find({"ctm", n});
  if (rt == s.end() || ctm == s.end()) {
    state.SkipWithError("run BM_CtmRender and BM_RtAntialiased at this size in the same run");
    return;
  }
  state.counters["rt_over_ctm"] = rt->second / ctm->second;
  auto scene_tol = s.find({"ctm_scene_tol", n});
  if (scene_tol != s.end()) state.counters["rt_over_ctm_scene_tol"] = rt->second / scene_tol->second;
  state.counters["ctm_s"] = ctm->second;
  state.counters["rt_s"] = rt->second;
}

BENCHMARK(BM_CtmBuild)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CtmRender)->Arg(512)->Arg(2048)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CtmRender)->Arg(4096)->Arg(8192)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CtmRenderSceneTol)->Arg(4096)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RtAntialiased)->Arg(512)->Arg(2048)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RtAntialiased)->Arg(4096)->Arg(8192)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Ratio)->Arg(512)->Arg(2048)->Arg(4096)->Arg(8192)->Iterations(1);

}  // namespace
}  // namespace catoptric
