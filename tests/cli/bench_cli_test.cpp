// `catoptric bench` and `catoptric export-pov` from the command line: a tiny bench run writes
// the report and SVG charts that parse; bad options exit 2 and write nothing.
#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <sstream>

#include <filesystem>

#include "report/bench_suite.hpp"
#include "test_support.hpp"

namespace catoptric {
namespace {

using test::file_exists;
using test::run_cli;
using test::source_path;

TEST(CliBench, TinyRunWritesReportAndCharts) {
  const std::string dir = test::temp_dir() + "/report";
  const auto r = run_cli("bench --quick --out " + dir + " --samples " + source_path("samples") +
                         " --only d,accuracy,stability --scenes two-spheres --cases near-touching"
                         " --size 48 --stability-size 48 --jobs 2 --timeout 30");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("bench: report written"), std::string::npos) << r.err;
  const std::string md = test::read_file(dir + "/README.md");
  for (const char* want : {"## Headlines", "Cost against d", "## 2. Speed against accuracy",
                           "### two-spheres", "## 3. Stability", "near-touching", "| rt |"})
    EXPECT_NE(md.find(want), std::string::npos) << want;
  EXPECT_TRUE(file_exists(dir + "/results.csv"));
  int svgs = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".svg") continue;
    ++svgs;
    const auto x = test::run_shell("xmllint --noout '" + e.path().string() + "' 2>&1");
    EXPECT_EQ(x.exit_code, 0) << e.path() << ": " << x.out;
    // Every chart linked from the report.
    EXPECT_NE(md.find("(" + e.path().filename().string() + ")"), std::string::npos) << e.path();
  }
  EXPECT_EQ(svgs, 4);  // time-d, memory-d; two-spheres' mean and over-4/255 charts
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
}

// Issue 11: every sample through the CTM and rt at 4 x 4 in one run, and the report's ratio is
// the two CPU times of results.csv divided.
TEST(CliBench, SamplesSectionPrintsCtmOverRtFromTheSameRun) {
  const std::string dir = test::temp_dir() + "/report";
  const auto r = run_cli("bench --quick --out " + dir + " --samples " + source_path("samples") +
                         " --only samples --methods rt,ctm --no-pov --jobs 2 --timeout 60");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = test::read_file(dir + "/README.md");
  EXPECT_NE(md.find("CTM against rt at 4 x 4 samples on every sample"), std::string::npos);
  std::map<std::string, std::map<std::string, double>> cpu;  // scene -> curve -> CPU s
  std::istringstream csv(test::read_file(dir + "/results.csv"));
  const std::regex row("samples,\"([^\"]+)\",\"([^\"]+)\",[^,]*,[^,]*,[^,]*,[^,]*,[^,]*,[^,]*,\"ok\",([0-9.]+),.*");
  std::smatch m;
  for (std::string line; std::getline(csv, line);)
    if (std::regex_match(line, m, row)) cpu[m[1]][m[2]] = std::stod(m[3]);
  for (const char* sample : bench::kBenchSamples) {
    ASSERT_TRUE(cpu[sample].count("ctm") && cpu[sample].count("rt spp 4")) << sample;
    const std::regex table("\\| " + std::string(sample) + " \\|[^\\n]* ([0-9.]+) \\|\\n");
    ASSERT_TRUE(std::regex_search(md, m, table)) << sample;
    // The CSV keeps four decimals of each time: the ratio within 1 % and the table's rounding.
    const double ratio = cpu[sample]["ctm"] / cpu[sample]["rt spp 4"];
    EXPECT_NEAR(std::stod(m[1]), ratio, 0.006 + 0.01 * ratio) << sample;
  }
}

TEST(CliBench, HelpAndBadOptions) {
  auto r = run_cli("bench --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--quick"), std::string::npos) << r.out;
  const std::string dir = test::temp_dir() + "/never";
  r = run_cli("bench --out " + dir + " --only bogus --samples " + source_path("samples"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bogus"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(dir + "/README.md"));
  r = run_cli("bench --out " + dir + " --samples /nonexistent");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--samples"), std::string::npos) << r.err;
  r = run_cli("bench --out " + dir + " --methods nosuch --samples " + source_path("samples"));
  EXPECT_EQ(r.exit_code, 2);
}

TEST(CliExportPov, WritesTheFileOrExitsTwo) {
  const std::string dir = test::temp_dir();
  auto r = run_cli("export-pov " + source_path("samples/five-balls.json") + " -o " + dir +
                   "/f.pov --depth 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string t = test::read_file(dir + "/f.pov");
  EXPECT_NE(t.find("max_trace_level 3"), std::string::npos);
  int spheres = 0;
  for (size_t at = t.find("sphere {"); at != std::string::npos; at = t.find("sphere {", at + 1))
    ++spheres;
  EXPECT_EQ(spheres, 5);
  test::write_file(dir + "/bad.json", R"({"spheres": []})");
  r = run_cli("export-pov " + dir + "/bad.json -o " + dir + "/bad.pov");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(file_exists(dir + "/bad.pov"));
}

}  // namespace
}  // namespace catoptric
