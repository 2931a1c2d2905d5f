// The options only some drivers read (DriverInfo::reads): each driver's row in the registry says
// which, and the command line warns about the others. Checked by what each driver writes: an
// option a driver claims changes its file, and one it does not claim leaves the file as it was,
// with a warning.
#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <utility>
#include <vector>

#include "registry/driver_registry.hpp"
#include "test_support.hpp"

namespace catoptric {
namespace {

using test::run_cli;

// The file's bytes; a PDF's with its streams expanded by qpdf and without the time Cairo wrote
// into it and the file ID made from it, which is all that differs between two runs.
std::string contents(const std::string& path) {
  if (path.size() < 4 || path.compare(path.size() - 4, 4, ".pdf") != 0)
    return test::read_file(path);
  const auto r = test::run_shell("qpdf --qdf --object-streams=disable --static-id '" + path +
                                 "' '" + path + ".qdf'");
  EXPECT_EQ(r.exit_code, 0) << path << ": " << r.err;
  const std::string qdf =
      std::regex_replace(test::read_file(path + ".qdf"),
                         std::regex("/CreationDate \\(D:[0-9Z+'-]*\\)"), "/CreationDate ()");
  return std::regex_replace(qdf, std::regex("/ID \\[<[0-9a-f]*>"),
                            "/ID [<>");  // made from the date
}

TEST(DriverOptions, EveryDriverReadsTheOptionsItsRowClaimsAndWarnsAboutTheRest) {
  const std::string dir = test::temp_dir(), forest = dir + "/protein.cpf";
  // Phong atoms with limb estimates and fast-changing fields, so that every option has
  // something to change.
  const auto built = run_cli("build '" + test::source_path("samples/3al1.pdb") +
                             "' --size 120x77 -q -o '" + forest + "'");
  ASSERT_EQ(built.exit_code, 0) << built.err;
  const std::vector<std::pair<const char*, unsigned>> options = {
      {"--outlines", drivers::kReadsOutlines},
      {"--svg-flatness 0", drivers::kReadsSvgFlatness},
      {"--pdf-fast-cells", drivers::kReadsPdfFastCells},
      {"--flat-estimates", drivers::kReadsFlatEstimates},
      {"--hpgl2", drivers::kReadsHpgl2},
      {"--hatch", drivers::kReadsHatch},
      {"--pnm-kind pgm", drivers::kReadsPnmKind}};
  for (const drivers::DriverInfo& d : drivers::driver_registry()) {
    const std::string ext =
        std::string(d.extensions).substr(0, std::string(d.extensions).find(' '));
    // A plotter draws on its page (A4 by default), not at a size.
    const std::string size = d.capabilities & drivers::kPens ? "" : " --size 240x154";
    const std::string draw =
        "draw '" + forest + "' --driver " + d.name + size + " -o '" + dir + "/";
    // A plotter draws outlines anyway: there --outlines turns the hatch off, so it is tried over
    // --hatch.
    const auto base = run_cli(draw + "base." + ext + "'");
    ASSERT_EQ(base.exit_code, 0) << d.name << ": " << base.err;
    EXPECT_EQ(base.err.find("ignored"), std::string::npos) << d.name << ": " << base.err;
    const std::string plain = contents(dir + "/base." + ext);
    for (const auto& [option, flag] : options) {
      const bool over_hatch = flag == drivers::kReadsOutlines && (d.reads & drivers::kReadsHatch);
      if (over_hatch) ASSERT_EQ(run_cli(draw + "hatch." + ext + "' --hatch").exit_code, 0);
      const std::string before = over_hatch ? contents(dir + "/hatch." + ext) : plain;
      const auto r = run_cli(draw + "with." + ext + "' " + option + (over_hatch ? " --hatch" : ""));
      ASSERT_EQ(r.exit_code, 0) << d.name << " " << option << ": " << r.err;
      const bool claimed = (d.reads & flag) != 0;
      const bool changed = contents(dir + "/with." + ext) != before;
      EXPECT_EQ(changed, claimed) << d.name << " " << option
                                  << (claimed ? " is claimed but changes nothing"
                                              : " changes the file but is not claimed");
      const std::string name = std::string(option).substr(0, std::string(option).find(' '));
      EXPECT_EQ(
          r.err.find(name + " ignored: not read by the " + d.name + " driver") != std::string::npos,
          !claimed)
          << d.name << " " << option << ": " << r.err;
    }
  }
  // Quiet: no warning. A method's rows: the estimates' flag is read by the CTM's alone.
  EXPECT_EQ(run_cli("draw '" + forest + "' -o '" + dir + "/q.png' --hpgl2 -q").err, "");
  const std::string render = "render '" + test::source_path("samples/two-spheres.json") +
                             "' --size 64x48 -o '" + dir + "/r.png' --flat-estimates";
  EXPECT_NE(run_cli(render).err.find("--flat-estimates ignored: not read by the rt method's rows"),
            std::string::npos);
  EXPECT_EQ(run_cli(render + " --method ctm").err.find("ignored"), std::string::npos);
  test::run_shell("rm -rf '" + dir + "'");
}

}  // namespace
}  // namespace catoptric
