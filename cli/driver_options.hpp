// Options that choose and configure an output driver, shared by `draw` and `render`.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "driver.hpp"

namespace catoptric::cli {

struct DriverArgs {
  std::string driver;
  drivers::DriverOptions opt;
  bool no_fit = false;
};

// --driver, --page, --dpi, --margin, --no-fit, --pnm-kind, --outlines, --hpgl2, --hatch.
// (--size, --bit-depth and --threads belong to each command, which copies them into opt.)
void add_driver_options(CLI::App* cmd, DriverArgs& args);

// The driver named by --driver, else the one for the output's extension; throws InputError.
const drivers::DriverInfo& choose_driver(const DriverArgs& args, const std::string& output);

}  // namespace catoptric::cli
