// `catoptric draw F.cpf -o OUT`: a forest file through one output driver (docs/drivers.md).
#include <algorithm>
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

std::unique_ptr<forest::FileForestSource> open_forest(const std::string& path, int threads) {
  if (path != "-") return std::make_unique<forest::FileForestSource>(path, threads);
  // stdin is not seekable: hold the file in memory.
  std::string data((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
  return std::make_unique<forest::FileForestSource>(forest::memory_bytes(std::move(data)),
                                                     "<stdin>", threads);
}

// A forest drawn much larger than it was built for: its boundaries are within 3/4 of its
// tolerance of the true curves (docs/ctm.md), which at this size is more than the quarter pixel
// a build at this size would keep to. Said once on stderr, with the --tol that would.
void warn_if_coarse(const forest::Forest& h, const std::string& path, int width, int height) {
  if (width <= 0 || height <= 0 || !(h.tolerance > 0)) return;
  // The picture is scaled to fit the device: one device pixel, in image-plane units.
  const double pixel = std::max(2 * h.camera.half_width / width, 2 * h.camera.half_height / height);
  if (h.tolerance <= 0.5 * pixel) return;
  std::fprintf(stderr,
               "warning: %s: built to a tolerance of %.3g pixels at %dx%d, so its edges may be up "
               "to %.2g pixels off; for a quarter pixel, build it with --tol %.3g\n",
               path.c_str(), h.tolerance / pixel, width, height, 0.75 * h.tolerance / pixel,
               0.25 * pixel / (2 * h.camera.half_height));
}

}  // namespace

Action add_draw(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "draw", "Draw a forest file (.cpf) with an output driver (see `catoptric drivers`)");
  struct Args {
    std::string input, output, size;
    DriverArgs drv;
    bool quiet = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("FOREST", a->input, "Forest file (.cpf), or - for stdin")->required();
  cmd->add_option("-o,--output", a->output,
                  "Output file, or - for stdout (then --driver is required)")
      ->required();
  cmd->add_option("--size", a->size, "Device size WxH in pixels");
  cmd->add_option("--bit-depth", a->drv.opt.bit_depth, "Raster bits per channel: 8 or 16 (pbm: 1)");
  cmd->add_option("--threads", a->drv.opt.threads, "Threads reading the forest and drawing it (0: all cores)");
  cmd->add_flag("--progress", a->drv.opt.progress, "Progress on stderr");
  cmd->add_flag("-q,--quiet", a->quiet, "No warning on stderr (a forest drawn much larger than it was built for)");
  add_driver_options(cmd, a->drv);
  return [a]() {
    const drivers::DriverInfo* info = &choose_driver(a->drv, a->output);
    warn_unread_driver_options(a->drv, *info, a->quiet);
    drivers::DriverOptions& opt = a->drv.opt;
    if (!a->size.empty()) parse_size(a->size, "--size", opt.width_px, opt.height_px);
    if (opt.threads < 0) throw InputError("--threads: must be >= 0");
    opt.fit = !a->drv.no_fit;
    auto source = open_forest(a->input, opt.threads);  // before the output exists: a bad input leaves nothing
    OutputFile out(a->output);
    info->draw(*source, opt, out);
    out.commit();
    if (!a->quiet) warn_if_coarse(source->header(), a->input, opt.width_px, opt.height_px);
    return 0;
  };
}

}  // namespace catoptric::cli
