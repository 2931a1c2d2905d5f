// `catoptric draw F.cpf -o OUT`: a forest file through one output driver (docs/drivers.md).
#include <cstdio>
#include <iostream>
#include <iterator>
#include <memory>

#include "cli/commands.hpp"
#include "cli/driver_options.hpp"
#include "driver.hpp"
#include "forest/file/forest_file.hpp"
#include "forest/file/forest_source_file.hpp"
#include "io/output_file.hpp"
#include "core/error.hpp"

namespace catoptric::cli {

namespace {

std::unique_ptr<forest::FileForestSource> open_forest(const std::string& path) {
  if (path != "-") return std::make_unique<forest::FileForestSource>(path);
  // stdin is not seekable: hold the file in memory.
  std::string data((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
  return std::make_unique<forest::FileForestSource>(forest::memory_bytes(std::move(data)),
                                                     "<stdin>");
}

}  // namespace

Action add_draw(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "draw", "Draw a forest file (.cpf) with an output driver (see `catoptric drivers`)");
  struct Args {
    std::string input, output, size;
    DriverArgs drv;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("FOREST", a->input, "Forest file (.cpf), or - for stdin")->required();
  cmd->add_option("-o,--output", a->output,
                  "Output file, or - for stdout (then --driver is required)")
      ->required();
  cmd->add_option("--size", a->size, "Device size WxH in pixels");
  cmd->add_option("--bit-depth", a->drv.opt.bit_depth, "Raster bits per channel: 8 or 16 (pbm: 1)");
  cmd->add_option("--threads", a->drv.opt.threads, "Rasteriser threads (0: all cores)");
  cmd->add_flag("--progress", a->drv.opt.progress, "Progress on stderr");
  add_driver_options(cmd, a->drv);
  return [a]() {
    const drivers::DriverInfo* info = &choose_driver(a->drv, a->output);
    drivers::DriverOptions& opt = a->drv.opt;
    if (!a->size.empty()) parse_size(a->size, "--size", opt.width_px, opt.height_px);
    if (opt.threads < 0) throw InputError("--threads: must be >= 0");
    opt.fit = !a->drv.no_fit;
    auto source = open_forest(a->input);  // before the output exists: a bad input leaves nothing
    OutputFile out(a->output);
    info->draw(*source, opt, out);
    out.commit();
    return 0;
  };
}

}  // namespace catoptric::cli
