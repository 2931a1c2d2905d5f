// An input that crashed the forest fuzzer in the SVG driver (docs/fuzzing.md), kept in its
// corpus: a forest whose image plane is 1e300 wide and 0.3 high, drawn at its native scale,
// put the picture's corner at x = -7.6e302 device units, whose 306 digits overran the driver's
// 32-byte number buffer. It must now draw, and write the number whole.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>

#include "test_support.hpp"

namespace catoptric::test {
namespace {

TEST(SvgFuzzRegression, HugeCoordinatesAreWrittenWhole) {
  const std::string in = source_path("fuzz/corpus/forest_fuzz/regress-svg-huge-coordinates.cpf");
  const std::string out = temp_dir() + "/huge.svg";
  const RunResult r = run_cli("draw '" + in + "' -o '" + out + "' --size 64x48 --no-fit");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const RunResult lint = run_shell("xmllint --noout '" + out + "'");
  EXPECT_EQ(lint.exit_code, 0) << lint.err;
  // The clip rectangle's corner: 32 - 1e300 * (480 / (2 * 0.3153)) device units.
  std::smatch m;
  const std::string svg = read_file(out);
  ASSERT_TRUE(std::regex_search(svg, m, std::regex("<clipPath id=\"picture\"><rect x=\"([-0-9.]+)\"")));
  const double x = std::stod(m[1].str());
  EXPECT_GT(m[1].length(), 300);
  EXPECT_NEAR(x / -7.6118e302, 1.0, 1e-4) << m[1].str().substr(0, 20);
}

}  // namespace
}  // namespace catoptric::test
