// `catoptric draw F.cpf -o OUT`: a forest file through one output driver (docs/drivers.md).
#include <cstdio>
#include <iostream>
#include <iterator>
#include <memory>

#include "cli/commands.hpp"
#include "driver.hpp"
#include "forest/forest_file.hpp"
#include "forest_source_file.hpp"
#include "io/output_file.hpp"
#include "util/error.hpp"

namespace catoptric::cli {

namespace {

std::unique_ptr<drivers::FileForestSource> open_forest(const std::string& path) {
  if (path != "-") return std::make_unique<drivers::FileForestSource>(path);
  // stdin is not seekable: hold the file in memory.
  std::string data((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
  return std::make_unique<drivers::FileForestSource>(forest::memory_bytes(std::move(data)),
                                                     "<stdin>");
}

}  // namespace

Action add_draw(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "draw", "Draw a forest file (.cpf) with an output driver (see `catoptric drivers`)");
  struct Args {
    std::string input, output, driver, size;
    drivers::DriverOptions opt;
    bool no_fit = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("FOREST", a->input, "Forest file (.cpf), or - for stdin")->required();
  cmd->add_option("-o,--output", a->output,
                  "Output file, or - for stdout (then --driver is required)")
      ->required();
  cmd->add_option("--driver", a->driver, "Driver name (default: from the output's extension)");
  cmd->add_option("--size", a->size, "Device size WxH in pixels");
  cmd->add_option("--page", a->opt.page,
                  "Page: a3, a4, a5, letter, legal, or WxH with mm, cm or in");
  cmd->add_option("--dpi", a->opt.dpi,
                  "Device resolution for --page and print headers (default: the driver's)");
  cmd->add_option("--margin", a->opt.margin_mm, "Blank margin in millimetres");
  cmd->add_flag("--no-fit", a->no_fit,
                "Keep the forest's native raster size, centred, instead of fitting the page");
  cmd->add_option("--bit-depth", a->opt.bit_depth, "Raster bits per channel: 8 or 16 (pbm: 1)");
  cmd->add_option("--pnm-kind", a->opt.pnm_kind,
                  "pnm driver: pbm, pgm or ppm (default: by extension)");
  cmd->add_option("--threads", a->opt.threads, "Rasteriser threads (0: all cores)");
  cmd->add_flag("--outlines", a->opt.outlines, "Outlines only (vector drivers that support it)");
  cmd->add_flag("--hpgl2", a->opt.hpgl2, "HP-GL/2 instead of HP-GL/1 (hpgl driver)");
  cmd->add_flag("--hatch", a->opt.hatch, "Hatch fills (hpgl driver)");
  cmd->add_flag("--progress", a->opt.progress, "Progress on stderr");
  return [a]() {
    const drivers::DriverInfo* info = nullptr;
    if (!a->driver.empty()) {
      info = drivers::find_driver(a->driver);
      if (!info)
        throw InputError("--driver: unknown driver \"" + a->driver +
                         "\" (see `catoptric drivers`)");
    } else if (a->output == "-") {
      throw InputError("--driver: required when the output is stdout (-)");
    } else {
      info = drivers::driver_for_path(a->output);
      if (!info)
        throw InputError(a->output + ": no driver for extension \"" + file_extension(a->output) +
                         "\" (give --driver; see `catoptric drivers`)");
    }
    if (!a->size.empty()) parse_size(a->size, "--size", a->opt.width_px, a->opt.height_px);
    if (a->opt.threads < 0) throw InputError("--threads: must be >= 0");
    a->opt.fit = !a->no_fit;
    auto source = open_forest(a->input);  // before the output exists: a bad input leaves nothing
    OutputFile out(a->output);
    info->draw(*source, a->opt, out);
    out.commit();
    return 0;
  };
}

}  // namespace catoptric::cli
