// The scan-plane method streaming the five-ball sample to a sink that discards every row, with
// the process's peak resident memory (VmHWM) and the sweep's peak active set as counters: the
// memory must follow the active set, not the image height.
//   build/catoptric_bench --benchmark_filter=BM_SpaStream16384
//   build/catoptric_bench --benchmark_filter='BM_SpaStream/4096'   # compare: run each alone,
//                                                                   # VmHWM is per process
#include <benchmark/benchmark.h>

#include <fstream>
#include <string>

#include "methods/spa/spa.hpp"
#include "scene/scene_load.hpp"

namespace catoptric {
namespace {

struct DiscardSink : RowSink {
  long rows_seen = 0;
  void rows(int, int count, const double*) override { rows_seen += count; }
};

// A field of /proc/self/status in MB ("VmHWM": the peak resident set so far).
double proc_status_mb(const std::string& field) {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind(field + ":", 0) == 0)
      return std::stod(line.substr(field.size() + 1)) / 1024.0;  // kB
  return 0;
}

void spa_stream(benchmark::State& state, int size) {
  const Scene scene =
      load_scene_file(std::string(CATOPTRIC_SOURCE_DIR) + "/samples/five-balls.json").scene;
  RenderRequest req;
  req.width = req.height = size;
  const double hwm_before = proc_status_mb("VmHWM");
  SpaStats stats;
  DiscardSink sink;
  for (auto _ : state) render_spa_stats(scene, req, sink, stats);
  state.counters["peak_rss_MB"] = proc_status_mb("VmHWM");
  state.counters["rss_before_MB"] = hwm_before;
  state.counters["band_buffer_MB"] =
      double(stats.band_rows) * size * 3 * sizeof(double) / (1 << 20);
  state.counters["nodes"] = double(stats.nodes_created);
  state.counters["peak_active_nodes"] = double(stats.peak_active_nodes);
  state.counters["peak_active_vertices"] = double(stats.peak_active_vertices);
  state.counters["peak_resident_nodes"] = double(stats.peak_resident_nodes);
  state.counters["peak_resident_vertices"] = double(stats.peak_resident_vertices);
  state.counters["trace_s"] = stats.trace_seconds;
  state.counters["Mpixel/s"] =
      benchmark::Counter(double(size) * size / 1e6, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_SpaStream(benchmark::State& state) {
  spa_stream(state, int(state.range(0)));
}
void BM_SpaStream16384(benchmark::State& state) {
  spa_stream(state, 16384);
}

BENCHMARK(BM_SpaStream)
    ->Arg(1024)
    ->Arg(4096)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_SpaStream16384)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace catoptric
