#include <cstdio>

#include "cli/commands.hpp"
#include "cli/driver_options.hpp"
#include "core/error.hpp"
#include "forest/memory_forest_source.hpp"
#include "methods/ctm/ctm_render.hpp"
#include "methods/ctm/forest_convert.hpp"
#include "methods/method.hpp"
#include "methods/shared/region_method.hpp"
#include "scene/camera.hpp"
#include "import/scene_or_structure.hpp"
#include "scene/scene_load.hpp"

namespace catoptric::cli {
namespace {
struct RenderArgs {
  std::string scene, out, format, method, size;
  std::map<std::string, std::string> variants;  // the methods' own options
  DriverArgs drv;
  int spp = 1, depth = -1, threads = 0, bit_depth = 8;
  double tol = 0;
  bool quiet = false;
};

const Scene& load(const RenderArgs& a, LoadedScene& loaded) {
  loaded = import::load_scene_or_structure(a.scene, a.format);
  if (!a.quiet)
    for (const std::string& w : loaded.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  return loaded.scene;
}

drivers::DriverOptions driver_options(RenderArgs& a) {
  drivers::DriverOptions opt = a.drv.opt;
  opt.bit_depth = a.bit_depth;
  opt.threads = a.threads;
  opt.progress = !a.quiet;
  opt.fit = !a.drv.no_fit;
  return opt;
}

// `render SCENE -o OUT.pdf` and the like: the CTM's forest drawn by a driver in one go.
int render_through_driver(RenderArgs& a) {
  const drivers::DriverInfo& info = choose_driver(a.drv, a.out);
  warn_unread_driver_options(a.drv, info, a.quiet);
  LoadedScene loaded;
  const Scene& scene = load(a, loaded);
  drivers::DriverOptions opt = driver_options(a);
  if (!a.size.empty()) parse_size(a.size, "--size", opt.width_px, opt.height_px);
  CtmOptions copt;
  const Camera cam(scene);
  if (a.tol > 0) copt.tol = a.tol * 2 * cam.half_height();
  // At a size: its pixel, when finer than the scene's.
  if (opt.width_px > 0 && opt.height_px > 0) fit_to_output(copt, scene, opt.width_px, opt.height_px);
  copt.max_depth = a.depth;
  copt.threads = a.threads;
  copt.progress = !a.quiet;
  // A raster driver draws the subdivision view alone (raster/band_render.hpp), at its size.
  const ForestUse use = info.raster ? ForestUse::kRaster : ForestUse::kVector;
  if (info.raster) copt.measure_below_px = kRasterMeasureBelowPixels;
  forest::MemoryForestSource source(ctm_to_forest(scene, ctm_build(scene, copt), copt.threads, use));
  OutputFile out(a.out);
  info.draw(source, opt, out);
  out.commit();
  return 0;
}

// A method's rows streamed into a raster driver (png, pnm, pwg) at the scene's size or --size.
int render_rows(RenderArgs& a) {
  const RenderMethod* method = find_render_method(a.method);
  if (!method)
    throw InputError("--method: unknown method \"" + a.method + "\" (see render --help)");
  // A method's rows take only the raster format's options, and the estimates' flag where the
  // method reads it.
  const drivers::DriverInfo& driver = raster_output_driver(a.drv, a.out);
  const unsigned estimates = method->reads_flat_estimates ? drivers::kReadsFlatEstimates : 0u;
  warn_unread_driver_options(
      a.drv, driver.reads & (drivers::kReadsPnmKind | estimates),
      "the " + a.method + " method's rows through the " + driver.name + " driver", a.quiet);
  LoadedScene loaded;
  const Scene& scene = load(a, loaded);
  RenderRequest req;
  req.width = scene.width;
  req.height = scene.height;
  if (!a.size.empty()) {
    parse_size(a.size, "--size", req.width, req.height);
    check_aspect(scene.width, scene.height, req.width, req.height, "--size");
  }
  req.spp = a.spp;
  req.max_depth = a.depth;
  req.threads = a.threads;
  req.progress = !a.quiet;
  if (a.tol > 0) req.tol = a.tol * 2 * Camera(scene).half_height();
  req.variants = a.variants;
  req.flat_estimates = a.drv.opt.flat_estimates;
  drivers::DriverOptions opt = driver_options(a);
  opt.page.clear();  // the raster is the method's; a page size has nothing to place
  OutputFile out(a.out);
  const auto writer = open_raster_output(a.drv, opt, req.width, req.height, out);
  method->render(scene, req, *writer);
  writer->finish();
  out.commit();
  return 0;
}

}  // namespace

Action add_render(CLI::App& app) {
  auto* cmd = app.add_subcommand("render", "Render a scene to an image file");
  auto a = std::make_shared<RenderArgs>();
  std::string methods;
  for (const RenderMethod& m : render_methods()) methods += "\n  " + m.name + ": " + m.summary;
  cmd->add_option("SCENE", a->scene, "Scene file (JSON, catoptric-scene/1), or - for stdin; or a structure file (.pdb .cif .xyz .sdf ..., or .cif.gz and the like: imported with import's defaults)")->required();
  add_format_option(cmd, a->format);
  cmd->add_option("-o,--output", a->out,
                  "Output file; its extension picks the driver (.png .ppm .pgm .pwg .pdf .svg "
                  ".hpgl ...; `catoptric drivers`); - for stdout (PPM unless --driver)")
      ->required();
  cmd->add_option("--method", a->method,
                  "Rendering method (default: rt for .png/.ppm, ctm for every other driver); "
                  "vector outputs need ctm:" +
                      methods);
  cmd->add_option("--size", a->size, "Raster size WxH (default: the scene's image size; must keep its aspect ratio)");
  cmd->add_option("--spp", a->spp, "N: N x N stratified samples per pixel (box filter)")->check(CLI::Range(1, 64))->capture_default_str();
  cmd->add_option("--depth", a->depth, "Levels of reflection (overrides the scene's max_depth)")->check(CLI::Range(0, 16));
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores)")->check(CLI::Range(0, 1024))->capture_default_str();
  cmd->add_option("--bit-depth", a->bit_depth, "Bits per channel: 8 or 16")->check(CLI::IsMember({8, 16}))->capture_default_str();
  cmd->add_option("--tol", a->tol, "ctm, mpa, spa: geometric tolerance as a fraction of the image height (default: a quarter of the output pixel or of the scene's, whichever is finer)")->check(CLI::PositiveNumber);
  add_method_options(cmd, a->variants);
  cmd->add_flag("-q,--quiet", a->quiet, "No progress line on stderr");
  add_driver_options(cmd, a->drv);
  return [a]() {
    // .png, .ppm and stdout default to the ray tracer and take every method's rows, as do the
    // other raster drivers; ctm into any other output is drawn from its forest by the driver.
    const std::string ext = file_extension(a->out);
    const bool rows_default =
        a->drv.driver.empty() && (a->out == "-" || ext == "png" || ext == "ppm");
    if (a->method.empty()) a->method = rows_default ? "rt" : "ctm";
    return naming_the_scene(a->scene, [&] {
      return a->method == "ctm" && !rows_default ? render_through_driver(*a) : render_rows(*a);
    });
  };
}

}  // namespace catoptric::cli
