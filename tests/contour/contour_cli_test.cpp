// `catoptric contour` end to end: the JSON it writes, and exit 2 with a message for bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_support.hpp"

namespace catoptric {
namespace {

std::string sample(const std::string& name) {
  return test::source_path("samples/" + name);
}

TEST(ContourCli, WritesComponentsWithPointsAndBeziers) {
  const std::string out = test::temp_dir() + "/ba.json";
  const auto r =
      test::run_cli("contour '" + sample("two-spheres.json") + "' BA --eps 1e-4 -o '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(test::read_file(out));
  EXPECT_EQ(j["string"], "BA");
  EXPECT_DOUBLE_EQ(j["eps"].get<double>(), 1e-4);
  ASSERT_EQ(j["components"].size(), 1u);
  const auto& c = j["components"][0];
  EXPECT_GT(c["points"].size(), 20u);
  ASSERT_GT(c["beziers"].size(), 3u);
  for (const auto& b : c["beziers"]) {
    ASSERT_EQ(b.size(), 4u);
    for (const auto& p : b) ASSERT_EQ(p.size(), 2u);
  }
  // The chain is closed: the last cubic ends where the first begins.
  const auto& first = c["beziers"].front()[0];
  const auto& last = c["beziers"].back()[3];
  EXPECT_NEAR(first[0].get<double>(), last[0].get<double>(), 1e-12);
  EXPECT_NEAR(first[1].get<double>(), last[1].get<double>(), 1e-12);
}

TEST(ContourCli, StdoutByDefaultAndDotSeparatedNames) {
  const auto r = test::run_cli("contour '" + sample("molecule.json") + "' C0.C1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["string"], "C0.C1");
  EXPECT_FALSE(j["components"].empty());
}

TEST(ContourCli, BadStringsExitTwoWithAMessage) {
  const std::string scene = sample("two-spheres.json");
  struct Bad {
    const char* args;
    const char* message;
  } bad[] = {{"BZ", "no sphere named \"Z\""},
             {"AA", "twice in a row"},
             {"ABABABABABABABABAB", "above the limit 16"},
             {"BA --eps 0", "--eps"},
             {"BA --eps 2", "--eps"}};
  for (const Bad& b : bad) {
    const std::string out = test::temp_dir() + "/x.json";
    const auto r = test::run_cli("contour '" + scene + "' " + b.args + " -o '" + out + "'");
    EXPECT_EQ(r.exit_code, 2) << b.args;
    EXPECT_NE(r.err.find(b.message), std::string::npos) << b.args << ": " << r.err;
    EXPECT_FALSE(test::file_exists(out)) << b.args;  // nothing left behind
  }
}

}  // namespace
}  // namespace catoptric
