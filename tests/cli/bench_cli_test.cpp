// `catoptric bench` and `catoptric export-pov` from the command line: a tiny bench run writes
// the report and SVG charts that parse; bad options exit 2 and write nothing.
#include <gtest/gtest.h>

#include <filesystem>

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
