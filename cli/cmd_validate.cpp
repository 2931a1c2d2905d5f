#include <cstdio>

#include "cli/commands.hpp"
#include "scene/scene_load.hpp"

namespace catoptric::cli {

Action add_validate(CLI::App& app) {
  auto* cmd = app.add_subcommand("validate", "Check a scene against the format; print a one-line summary or the error");
  auto path = std::make_shared<std::string>();
  cmd->add_option("SCENE", *path, "Scene file (JSON, catoptric-scene/1), or - for stdin")->required();
  return [path]() {
    const LoadedScene loaded = load_scene_file(*path);
    for (const std::string& w : loaded.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    const Scene& s = loaded.scene;
    std::printf("%s: ok: %zu sphere%s, %s camera, %dx%d, max_depth %d, %s shading%s\n",
                path->c_str(), s.spheres.size(), s.spheres.size() == 1 ? "" : "s",
                s.camera.projection == Projection::kPerspective ? "perspective" : "orthographic",
                s.width, s.height, s.max_depth, s.shading == Shading::kFlat ? "flat" : "phong",
                s.shading == Shading::kPhong ? (", " + std::to_string(s.lights.size()) + " light(s)").c_str() : "");
    return 0;
  };
}

}  // namespace catoptric::cli
