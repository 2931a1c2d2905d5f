// `catoptric export-pov SCENE -o F.pov`: the scene as a POV-Ray 3.7 file (src/scene/pov_export.hpp).
#include <cstdio>

#include "cli/commands.hpp"
#include "io/output_file.hpp"
#include "scene/pov_export.hpp"
#include "scene/scene_load.hpp"

namespace catoptric::cli {

Action add_export_pov(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "export-pov", "Write the scene as a POV-Ray 3.7 scene file that renders the spec's picture");
  struct Args {
    std::string scene, out;
    int depth = -1;
    bool quiet = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("SCENE", a->scene, "Scene file (JSON, catoptric-scene/1), or - for stdin")
      ->required();
  cmd->add_option("-o,--output", a->out, "Output .pov file, or - for stdout")->required();
  cmd->add_option("--depth", a->depth, "Levels of reflection (overrides the scene's max_depth)")
      ->check(CLI::Range(0, 16));
  cmd->add_flag("-q,--quiet", a->quiet, "No warnings on stderr");
  cmd->footer(
      "Render it with the picture's size and no gamma, e.g.\n"
      "  povray +IF.pov +OF.png +W512 +H512 +FN16 -UA -D File_Gamma=1.0 +A0.0 +AM1 +R3 -J\n"
      "(docs/bench/README.md, \"POV-Ray\", says what is matched and how closely).");
  return [a]() {
    const LoadedScene loaded = load_scene_file(a->scene);
    if (!a->quiet)
      for (const std::string& w : loaded.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    const std::string text = pov_scene_text(loaded.scene, a->depth);
    OutputFile out(a->out);
    out.write(text.data(), text.size());
    out.commit();
    return 0;
  };
}

}  // namespace catoptric::cli
