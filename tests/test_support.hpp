// Helpers shared by the tests: sample paths, running the CLI, small scenes built in code.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "region/region.hpp"
#include "scene/scene.hpp"

namespace catoptric::test {

std::string source_path(const std::string& relative);  // path under the source tree
// A fresh directory for this test, removed with what it holds when the test passes (kept when
// it fails, or when CATOPTRIC_KEEP_TEST_DIRS is set).
std::string temp_dir();

struct RunResult {
  int exit_code;
  std::string out, err;
};
// Runs the catoptric binary with the given argument string (shell-quoted by the caller).
RunResult run_cli(const std::string& args);
RunResult run_shell(const std::string& command);

// A regular n-gon inscribed in the circle (c, r), counter-clockwise unless `clockwise`.
Polygon disc(Vec2 c, double r, int n, bool clockwise = false);

// A sphere for scenes built in code (phong fields at their defaults).
using catoptric::make_sphere;  // src/scene/scene.hpp

// A binary P6/P5 (maxval 255 or 65535) as netpbm tools write it, parsed here: `v` holds
// `channels` values in [0, 1] per pixel, rows top to bottom; empty (w = h = 0) if malformed.
struct Picture {
  int width = 0, height = 0, channels = 0;
  unsigned maxval = 0;
  std::vector<double> v;
};
Picture parse_pnm(const std::string& data);
// A picture file decoded by netpbm (a third-party reader): `pngtopnm` for .png, `pamtopnm`
// for netpbm files; empty if the tool fails.
Picture decode_with_netpbm(const std::string& path);

bool file_exists(const std::string& path);
// Whether the environment variable CI is "true": there a missing tool fails a test instead of
// skipping it.
bool in_ci();
// The number in environment variable `var` (a test's random seed drawn afresh, as
// CATOPTRIC_FAMILY_SEED and CATOPTRIC_RANDOM_SEED, docs/stability.md), else `suite`.
uint64_t seed_from_env(const char* var, uint64_t suite);
std::string read_file(const std::string& path);
void write_file(const std::string& path, const std::string& text);

}  // namespace catoptric::test
