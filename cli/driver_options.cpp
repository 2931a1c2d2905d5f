#include "cli/driver_options.hpp"
#include "registry/driver_registry.hpp"

#include <cstdio>

#include "io/output_file.hpp"
#include "core/error.hpp"

namespace catoptric::cli {

void add_driver_options(CLI::App* cmd, DriverArgs& a) {
  cmd->add_option("--driver", a.driver, "Driver name (default: from the output's extension; see `catoptric drivers`)");
  cmd->add_option("--page", a.opt.page, "Page: a3, a4, a5, letter, legal, or WxH with mm, cm or in");
  cmd->add_option("--dpi", a.opt.dpi, "Device resolution for --page and print headers (default: the driver's)");
  cmd->add_option("--margin", a.opt.margin_mm, "Blank margin in millimetres");
  cmd->add_flag("--no-fit", a.no_fit, "Keep the forest's native raster size, centred, instead of fitting the page");
  using namespace drivers;
  a.specific = {
      {cmd->add_option("--pnm-kind", a.opt.pnm_kind,
                       "pnm driver: pbm, pgm or ppm (default: by extension)"),
       kReadsPnmKind},
      {cmd->add_flag("--outlines", a.opt.outlines, "Outlines only (pdf, pdf-haru, svg, hpgl)"),
       kReadsOutlines},
      {cmd->add_option(
              "--svg-flatness", a.opt.svg_flatness,
              "svg driver: write curves as lines within this many pixels of them (0: as cubics)")
           ->check(CLI::Range(0.0, 16.0))
           ->capture_default_str(),
       kReadsSvgFlatness},
      {cmd->add_flag(
           "--pdf-fast-cells", a.opt.pdf_fast_cells,
           "pdf driver: where a phong field changes fast, paint each device unit flat in its mean "
           "too: closer at the drawn size in poppler and MuPDF, blocky when zoomed or printed "
           "finer"),
       kReadsPdfFastCells},
      {cmd->add_flag(
           "--flat-estimates", a.opt.flat_estimates,
           "Paint limb estimates in their one measured colour, not over their mirror's shading: "
           "the same at the build's size, squares when drawn larger"),
       kReadsFlatEstimates},
      {cmd->add_flag("--hpgl2", a.opt.hpgl2, "HP-GL/2 instead of HP-GL/1 (hpgl driver)"),
       kReadsHpgl2},
      {cmd->add_flag("--hatch", a.opt.hatch, "Hatch fills (hpgl driver)"), kReadsHatch},
  };
}

std::vector<std::string> unread_driver_options(const DriverArgs& a, unsigned reads) {
  std::vector<std::string> out;
  for (const auto& [option, flag] : a.specific)
    if (option->count() > 0 && !(reads & flag)) out.push_back(option->get_name());
  return out;
}

void warn_unread_driver_options(const DriverArgs& a, unsigned reads, const std::string& reader,
                                bool quiet) {
  if (quiet) return;
  for (const std::string& name : unread_driver_options(a, reads))
    std::fprintf(stderr, "warning: %s ignored: not read by %s\n", name.c_str(), reader.c_str());
}

void warn_unread_driver_options(const DriverArgs& a, const drivers::DriverInfo& driver,
                                bool quiet) {
  warn_unread_driver_options(a, driver.reads, std::string("the ") + driver.name + " driver", quiet);
}

const drivers::DriverInfo& choose_driver(const DriverArgs& a, const std::string& output) {
  if (!a.driver.empty()) {
    const drivers::DriverInfo* info = drivers::find_driver(a.driver);
    if (!info) throw InputError("--driver: unknown driver \"" + a.driver + "\" (see `catoptric drivers`)");
    return *info;
  }
  if (output == "-") throw InputError("--driver: required when the output is stdout (-)");
  const drivers::DriverInfo* info = drivers::driver_for_path(output);
  if (!info)
    throw InputError(output + ": no driver for extension \"" + file_extension(output) +
                     "\" (give --driver; see `catoptric drivers`)");
  return *info;
}

const drivers::DriverInfo& raster_output_driver(const DriverArgs& a, const std::string& output) {
  return a.driver.empty() && output == "-" ? *drivers::find_driver("pnm")
                                           : choose_driver(a, output);
}

std::unique_ptr<drivers::RowWriter> open_raster_output(const DriverArgs& a,
                                                       const drivers::DriverOptions& options,
                                                       int width, int height, OutputFile& out) {
  const drivers::DriverInfo& info = raster_output_driver(a, out.path());
  if (!info.raster)
    throw InputError(out.path() + ": the " + info.name +
                     " driver draws the CTM's forest only; use --method ctm or a raster output "
                     "(png, ppm, pgm, pbm, pwg)");
  return drivers::open_rows(*info.raster, width, height, options, out);
}

}  // namespace catoptric::cli
