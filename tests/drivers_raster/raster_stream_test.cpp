// End to end: forests built by the CTM from the sample scenes, drawn by the png/pnm drivers,
// against the reference ray tracer with 8 x 8 samples per pixel; and the streaming drivers'
// memory staying flat as the page gets taller (peak RSS of the child process via wait4).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>

#include "fixtures/forest_fixtures.hpp"
#include "forest/file/forest_file.hpp"
#include "test_support.hpp"

extern char** environ;

namespace catoptric::drivers {
namespace {

std::string ppm_pixels(const std::string& data) {
  // "P6\nW H\n255\n" as both writers emit it.
  size_t at = 0;
  for (int lines = 0; lines < 3; ++lines) at = data.find('\n', at) + 1;
  return data.substr(at);
}

TEST(RasterStream, CtmForestMatchesTheRayTracer) {
  const std::string dir = test::temp_dir();
  for (const char* scene : {"two-spheres", "phong-pair"}) {
    const std::string json = test::source_path(std::string("samples/") + scene + ".json");
    const std::string cpf = dir + "/" + scene + ".cpf";
    ASSERT_EQ(test::run_cli("build " + json + " -o " + cpf + " -q").exit_code, 0) << scene;
    const auto drawn = test::run_cli("draw " + cpf + " -o " + dir + "/a.ppm --size 256x192");
    ASSERT_EQ(drawn.exit_code, 0) << drawn.err;
    const auto rt =
        test::run_cli("render " + json + " -o " + dir + "/b.ppm --size 256x192 --spp 8 -q");
    ASSERT_EQ(rt.exit_code, 0) << rt.err;
    const std::string a = ppm_pixels(test::read_file(dir + "/a.ppm")),
                      b = ppm_pixels(test::read_file(dir + "/b.ppm"));
    ASSERT_EQ(a.size(), size_t(256 * 192 * 3));
    ASSERT_EQ(a.size(), b.size());
    double sum = 0;
    int worst = 0;
    for (size_t k = 0; k < a.size(); ++k) {
      const int d = std::abs(int(uint8_t(a[k])) - int(uint8_t(b[k])));
      sum += d, worst = std::max(worst, d);
    }
    // Exact coverage against a 64-sample box filter: they differ only at edges, by the
    // ray tracer's sampling error (at most 1/64 of an edge's contrast per sample row).
    EXPECT_LT(sum / a.size(), 0.5) << scene;  // in 8-bit levels
    EXPECT_LE(worst, 32) << scene;
  }
}

// Peak resident memory (KiB) of one catoptric run with stdout to /dev/null.
long child_peak_kib(const std::vector<std::string>& args) {
  std::vector<char*> argv{const_cast<char*>(CATOPTRIC_BINARY)};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, CATOPTRIC_BINARY, &fa, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  int status = 0;
  rusage ru{};
  wait4(pid, &status, 0, &ru);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  return ru.ru_maxrss;
}

TEST(RasterStream, MemoryDoesNotGrowWithHeight) {
  const std::string dir = test::temp_dir(), cpf = dir + "/many.cpf";
  forest::write_forest_file(fixtures::fixture_many(400), cpf);
  // The smaller of two runs: once in a clean-clone CI run (2026-12-18, with compiles running
  // beside it) one run's peak came out 10 MB above the others', which no rerun reproduced.
  const auto peak = [&](int height) {
    const std::vector<std::string> args{"draw", cpf, "-o", "-", "--driver", "pnm", "--pnm-kind", "pgm", "--size",
                                        "1500x" + std::to_string(height), "--threads", "1"};
    return std::min(child_peak_kib(args), child_peak_kib(args));
  };
  // One thread: how many bands are in flight at once then does not depend on how the pool's
  // threads happen to be scheduled on a loaded machine. Two tall runs are compared, so that
  // allocations made once per process (the allocator's arenas, the first bands' buffers) cancel.
  // 36000 more rows are 54 MB more output; a driver that kept the page would grow by as much.
  // What grew until 2026-12-23 (0.7 to 7 MiB, more on a loaded machine) was TBB's thread pool,
  // a thread now and then per band group (core/parallel_for.cpp); now nothing measurable. The
  // bound is an eighth of the output.
  const long small = peak(300), tall = peak(12000), taller = peak(48000);
  EXPECT_LT(taller - tall, 54000 / 8) << small << " / " << tall << " / " << taller << " KiB";
}

}  // namespace
}  // namespace catoptric::drivers
