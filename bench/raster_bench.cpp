// Streaming raster benchmarks. The headline: a 21600 x 21600 PGM of a forest file streamed
// through the real pnm driver and the lazy .cpf reader to /dev/null, reporting wall time and
// the process's peak resident memory (getrusage ru_maxrss; target < 64 MiB). Run alone so the
// peak is this benchmark's:
//   ./build-raster/catoptric_bench --benchmark_filter=StreamPgm21600
// CATOPTRIC_BENCH_FOREST=five.cpf runs it on the CTM's five-ball forest instead of the fixture.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "registry/driver_registry.hpp"
#include "fixtures/forest_fixtures.hpp"
#include "forest/file/forest_file.hpp"
#include "forest/file/forest_source_file.hpp"
#include "io/output_file.hpp"

namespace {

using namespace catoptric;

// CATOPTRIC_BENCH_FOREST=F.cpf benchmarks that forest (e.g. `catoptric build
// samples/five-balls.json -o five.cpf`); otherwise a 2000-disc fixture written to /tmp.
const std::string& bench_forest_file() {
  static const std::string path = [] {
    if (const char* given = std::getenv("CATOPTRIC_BENCH_FOREST")) return std::string(given);
    const std::string p = "/tmp/catoptric-raster-bench-" + std::to_string(getpid()) + ".cpf";
    forest::write_forest_file(fixtures::fixture_many(2000), p);
    std::atexit([] { std::remove(bench_forest_file().c_str()); });
    return p;
  }();
  return path;
}

// Runs one draw with stdout pointed at /dev/null (the driver writes to "-").
void draw_to_null(const char* driver, int width, int height, int threads) {
  forest::FileForestSource source(bench_forest_file());
  drivers::DriverOptions opt;
  opt.width_px = width, opt.height_px = height, opt.threads = threads, opt.pnm_kind = "pgm";
  std::fflush(stdout);
  const int saved = dup(1), null = open("/dev/null", O_WRONLY);
  dup2(null, 1);
  {
    OutputFile out("-");
    drivers::find_driver(driver)->draw(source, opt, out);
    out.commit();
  }
  std::fflush(stdout);
  dup2(saved, 1);
  close(saved), close(null);
}

double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;  // Linux: kilobytes
}

void BM_StreamPgm21600(benchmark::State& state) {
  for (auto _ : state) draw_to_null("pnm", 21600, 21600, 0);
  state.counters["peak_rss_MiB"] = peak_rss_mib();
  state.counters["Mpixel_per_s"] =
      benchmark::Counter(21600.0 * 21600 / 1e6, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_StreamPgm21600)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// Thread scaling at a moderate size: compare the 1- and 2-thread rows in one run.
void BM_StreamPgm4096(benchmark::State& state) {
  for (auto _ : state) draw_to_null("pnm", 4096, 4096, int(state.range(0)));
  state.counters["Mpixel_per_s"] =
      benchmark::Counter(4096.0 * 4096 / 1e6, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_StreamPgm4096)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
