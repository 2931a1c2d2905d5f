// Helpers shared by the tests: sample paths, running the CLI, small scenes built in code.
#pragma once

#include <string>

#include "scene/scene.hpp"

namespace catoptric::test {

std::string source_path(const std::string& relative);  // path under the source tree
std::string temp_dir();                                // a fresh directory for this test

struct RunResult {
  int exit_code;
  std::string out, err;
};
// Runs the catoptric binary with the given argument string (shell-quoted by the caller).
RunResult run_cli(const std::string& args);
RunResult run_shell(const std::string& command);

// A sphere for scenes built in code (phong fields at their defaults).
using catoptric::make_sphere;  // src/scene/scene.hpp

bool file_exists(const std::string& path);
std::string read_file(const std::string& path);
void write_file(const std::string& path, const std::string& text);

}  // namespace catoptric::test
