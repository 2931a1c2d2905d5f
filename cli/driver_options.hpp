// Options that choose and configure an output driver, shared by `draw` and `render`.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "common/raster_driver.hpp"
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

// A width x height raster written row by row to `out` through its driver's row-stream entry:
// the driver of --driver or the output's extension, pnm (PPM) for stdout without --driver.
// Throws InputError when that driver draws only forests (vector output).
std::unique_ptr<drivers::RowWriter> open_raster_output(const DriverArgs& args,
                                                       const drivers::DriverOptions& options,
                                                       int width, int height, OutputFile& out);

}  // namespace catoptric::cli
