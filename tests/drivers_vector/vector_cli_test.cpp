// The vector drivers through `catoptric draw`: chosen by extension (pdf -> Cairo, svg, hpgl,
// plt, hgl) or by --driver, each output accepted by its third-party checker.
#include <gtest/gtest.h>

#include "fixtures/forest_fixtures.hpp"
#include "forest/forest_file.hpp"
#include "test_support.hpp"

namespace catoptric::test {
namespace {

TEST(VectorCli, DrawPicksVectorDriversByExtension) {
  const std::string dir = temp_dir();
  const std::string cpf = dir + "/discs.cpf";
  forest::write_forest_file(fixtures::fixture_discs(), cpf);
  struct Want {
    const char* out;
    const char* extra;
    const char* check;  // shell command on the output; must exit 0
    const char* marker; // text the file must contain
  };
  const Want wants[] = {
      {"a.pdf", "", "qpdf --check", "cairo"},  // Cairo's producer string: the default driver
      {"b.pdf", "--driver pdf-haru", "qpdf --check", "Haru"},
      {"c.svg", "--outlines", "xmllint --noout", "stroke=\"#000000\""},
      {"d.plt", "", "hp2xx -q -m png -f /dev/null", "SP2;"},
      {"e.hgl", "--hpgl2 --hatch", "hp2xx -q -m png -f /dev/null", "BZ"},
  };
  for (const Want& w : wants) {
    SCOPED_TRACE(w.out);
    const std::string out = dir + "/" + w.out;
    const RunResult r = run_cli("draw '" + cpf + "' -o '" + out + "' " + w.extra);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const RunResult c = run_shell(std::string(w.check) + " '" + out + "'");
    EXPECT_EQ(c.exit_code, 0) << c.out << c.err;
    EXPECT_NE(read_file(out).find(w.marker), std::string::npos);
  }
}

TEST(VectorCli, BadPageIsInputErrorAndLeavesNoFile) {
  const std::string dir = temp_dir();
  const std::string cpf = dir + "/discs.cpf";
  forest::write_forest_file(fixtures::fixture_discs(), cpf);
  for (const char* out : {"x.pdf", "x.svg", "x.hpgl"}) {
    const RunResult r = run_cli("draw '" + cpf + "' -o '" + dir + "/" + out + "' --page b9");
    EXPECT_EQ(r.exit_code, 2) << out << ": " << r.err;
    EXPECT_NE(r.err.find("--page"), std::string::npos) << r.err;
    EXPECT_FALSE(file_exists(dir + "/" + out));
  }
}

TEST(VectorCli, HpglRefusesPixelSize) {
  const std::string dir = temp_dir();
  const std::string cpf = dir + "/discs.cpf";
  forest::write_forest_file(fixtures::fixture_discs(), cpf);
  const RunResult r = run_cli("draw '" + cpf + "' -o '" + dir + "/x.plt' --size 640x480");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--size"), std::string::npos) << r.err;
  EXPECT_FALSE(file_exists(dir + "/x.plt"));
}

}  // namespace
}  // namespace catoptric::test
