// Options that choose and configure an output driver, shared by `draw` and `render`.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "common/raster_driver.hpp"
#include "driver.hpp"

namespace catoptric::cli {

struct DriverArgs {
  std::string driver;
  drivers::DriverOptions opt;
  bool no_fit = false;
  // The options only some drivers read, with their DriverOptionUse flag (add_driver_options).
  std::vector<std::pair<const CLI::Option*, unsigned>> specific;
};

// --driver, --page, --dpi, --margin, --no-fit, --pnm-kind, --outlines, --hpgl2, --hatch.
// (--size, --bit-depth and --threads belong to each command, which copies them into opt.)
void add_driver_options(CLI::App* cmd, DriverArgs& args);

// The driver-specific options given on the command line that `driver` does not read, as
// "--hpgl2": of those `reads` (DriverOptionUse flags) allows, which is the driver's own unless a
// caller narrows it (a method's rows read no estimate flags but the CTM's).
std::vector<std::string> unread_driver_options(const DriverArgs& args, unsigned reads);
// Each of them as a warning on stderr, unless `quiet`: "warning: --hpgl2 ignored: not read by
// READER", READER as "the png driver".
void warn_unread_driver_options(const DriverArgs& args, unsigned reads, const std::string& reader,
                                bool quiet);
// The same for what `driver` reads, READER "the NAME driver".
void warn_unread_driver_options(const DriverArgs& args, const drivers::DriverInfo& driver,
                                bool quiet);

// The driver named by --driver, else the one for the output's extension; throws InputError.
const drivers::DriverInfo& choose_driver(const DriverArgs& args, const std::string& output);

// The driver open_raster_output writes through: choose_driver's, or pnm for stdout.
const drivers::DriverInfo& raster_output_driver(const DriverArgs& args, const std::string& output);

// A width x height raster written row by row to `out` through its driver's row-stream entry:
// the driver of --driver or the output's extension, pnm (PPM) for stdout without --driver.
// Throws InputError when that driver draws only forests (vector output).
std::unique_ptr<drivers::RowWriter> open_raster_output(const DriverArgs& args,
                                                       const drivers::DriverOptions& options,
                                                       int width, int height, OutputFile& out);

}  // namespace catoptric::cli
