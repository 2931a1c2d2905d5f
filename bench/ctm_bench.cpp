// CTM against the reference ray tracer on the five-ball sample, in one run so the ratios are
// fair:
//   build/catoptric_bench --benchmark_filter='Ctm|RtAntialiased'
// - BM_CtmBuild: the forest alone (independent of the output resolution);
// - BM_CtmRender/N: build plus exact area-coverage rasterisation at N x N;
// - BM_RtAntialiased/N: rt with 4 x 4 samples per pixel at N x N.
// At 8192 the ray tracer takes minutes; it runs once (Iterations(1)).
#include <benchmark/benchmark.h>

#include "ctm/ctm_build.hpp"
#include "pipeline/ctm_render.hpp"
#include "render/methods.hpp"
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

void BM_CtmRender(benchmark::State& state) {
  RenderRequest req;
  req.width = req.height = int(state.range(0));
  NullSink sink;
  for (auto _ : state) render_ctm(five_balls(), req, CtmOptions{}, sink);
  state.counters["Mpixel/s"] = benchmark::Counter(double(req.width) * req.height / 1e6, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_RtAntialiased(benchmark::State& state) {
  RenderRequest req;
  req.width = req.height = int(state.range(0));
  req.spp = 4;
  NullSink sink;
  for (auto _ : state) render_raytrace(five_balls(), req, sink);
  state.counters["Mpixel/s"] = benchmark::Counter(double(req.width) * req.height / 1e6, benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK(BM_CtmBuild)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CtmRender)->Arg(512)->Arg(2048)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CtmRender)->Arg(8192)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RtAntialiased)->Arg(512)->Arg(2048)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RtAntialiased)->Arg(8192)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace catoptric
