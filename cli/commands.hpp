// The catoptric command line: one function per subcommand, registered in main.cpp.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <map>
#include <string>

#include "core/error.hpp"

namespace catoptric::cli {

// Each subcommand adds itself to the app and returns the action to run when it was chosen.
// Actions return the exit code; they throw InputError for bad input (exit 2).
using Action = std::function<int()>;

Action add_render(CLI::App& app);
Action add_validate(CLI::App& app);
Action add_draw(CLI::App& app);     // forest file -> output driver
Action add_drivers(CLI::App& app);
Action add_info(CLI::App& app);
Action add_dump(CLI::App& app);
Action add_accuracy(CLI::App& app);
Action add_build(CLI::App& app);
Action add_contour(CLI::App& app);
Action add_export_pov(CLI::App& app);  // scene -> POV-Ray file
Action add_bench(CLI::App& app);       // docs/bench/ report
Action add_import(CLI::App& app);      // structure file -> scene (docs/import.md)

// Every method's own options from the registry (`--order`, `--z`, ...) into `variants`: option
// name -> chosen variant, preset to each option's default.
void add_method_options(CLI::App* cmd, std::map<std::string, std::string>& variants);

// "WxH" -> (W, H); throws InputError naming the option.
void parse_size(const std::string& text, const std::string& option, int& w, int& h);

// --format for commands that read a scene or a structure file (import/scene_or_structure.hpp).
void add_format_option(CLI::App* cmd, std::string& format);

// Checks that W' x H' keeps the scene's aspect ratio within one pixel.
void check_aspect(int scene_w, int scene_h, int w, int h, const std::string& option);

// Runs `body`; a region it cannot certify (UncertifiedError) is reported with the scene's file
// in front, as every other error about the scene is.
template <class F>
auto naming_the_scene(const std::string& scene, F&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const UncertifiedError& e) {
    throw UncertifiedError(scene + ": " + e.what());
  }
}

}  // namespace catoptric::cli
