#include <cstdio>

#include "cli/commands.hpp"
#include "cli/driver_options.hpp"
#include "methods/ctm/forest_convert.hpp"
#include "forest/memory_forest_source.hpp"
#include "methods/ctm/ctm_render.hpp"
#include "io/raster_writer.hpp"
#include "methods/method.hpp"
#include "scene/camera.hpp"
#include "import/scene_or_structure.hpp"
#include "scene/scene_load.hpp"
#include "core/error.hpp"

namespace catoptric::cli {
namespace {
struct RenderArgs {
  std::string scene, out, format, method, size, order = "exact", z = "ray";
  DriverArgs drv;
  int spp = 1, depth = -1, threads = 0, bit_depth = 8;
  double tol = 0;
  bool quiet = false;
};
}  // namespace

// `render SCENE -o OUT.pdf` and the like: the CTM's forest drawn by a driver in one go.
int render_through_driver(RenderArgs& a) {
  if (a.method != "ctm")
    throw InputError("--method " + a.method + ": the " + file_extension(a.out) +
                     " output is drawn from the CTM's forest; use --method ctm or a .png/.ppm output");
  const drivers::DriverInfo& info = choose_driver(a.drv, a.out);
  const LoadedScene loaded = import::load_scene_or_structure(a.scene, a.format);
  if (!a.quiet)
    for (const std::string& w : loaded.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  const Scene& scene = loaded.scene;
  drivers::DriverOptions& opt = a.drv.opt;
  if (!a.size.empty()) parse_size(a.size, "--size", opt.width_px, opt.height_px);
  opt.bit_depth = a.bit_depth;
  opt.threads = a.threads;
  opt.progress = !a.quiet;
  opt.fit = !a.drv.no_fit;
  CtmOptions copt;
  if (a.tol > 0) copt.tol = a.tol * 2 * Camera(scene).half_height();
  copt.max_depth = a.depth;
  copt.threads = a.threads;
  copt.progress = !a.quiet;
  forest::MemoryForestSource source(ctm_to_forest(scene, ctm_build(scene, copt)));
  OutputFile out(a.out);
  info.draw(source, opt, out);
  out.commit();
  return 0;
}

Action add_render(CLI::App& app) {
  auto* cmd = app.add_subcommand("render", "Render a scene to an image file");
  auto a = std::make_shared<RenderArgs>();
  std::string methods;
  for (const RenderMethod& m : render_methods()) methods += "\n  " + m.name + ": " + m.summary;
  cmd->add_option("SCENE", a->scene, "Scene file (JSON, catoptric-scene/1), or - for stdin; or a structure file (.pdb .cif .xyz .sdf ...: imported with import's defaults)")->required();
  add_format_option(cmd, a->format);
  cmd->add_option("-o,--output", a->out, "Output file; its extension picks the type: .png and .ppm directly, any other through a driver (.pdf .svg .hpgl .pwg .pgm ...; `catoptric drivers`); - for stdout (PPM unless --driver)")->required();
  cmd->add_option("--method", a->method, "Rendering method (default: rt for .png/.ppm, ctm for every other driver):" + methods);
  cmd->add_option("--size", a->size, "Raster size WxH (default: the scene's image size; must keep its aspect ratio)");
  cmd->add_option("--spp", a->spp, "N: N x N stratified samples per pixel (box filter)")->check(CLI::Range(1, 64))->capture_default_str();
  cmd->add_option("--depth", a->depth, "Levels of reflection (overrides the scene's max_depth)")->check(CLI::Range(0, 16));
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores)")->check(CLI::Range(0, 1024))->capture_default_str();
  cmd->add_option("--bit-depth", a->bit_depth, "Bits per channel: 8 or 16")->check(CLI::IsMember({8, 16}))->capture_default_str();
  cmd->add_option("--tol", a->tol, "ctm, mpa, spa: geometric tolerance as a fraction of the image height (default: a quarter pixel of the scene's image)")->check(CLI::PositiveNumber);
  cmd->add_option("--order", a->order, "mpa: painter's order within a mirror: exact (per overlap piece) or seed (distance from the mirror's centre, ch. 5)")->check(CLI::IsMember({"exact", "seed"}))->capture_default_str();
  cmd->add_option("--z", a->z, "mzm: depth for the z-test: ray (along the mirror ray) or seed (from the mirror's centre, ch. 6)")->check(CLI::IsMember({"ray", "seed"}))->capture_default_str();
  cmd->add_flag("-q,--quiet", a->quiet, "No progress line on stderr");
  add_driver_options(cmd, a->drv);
  return [a]() {
    // Raster files are written directly; everything else goes through a driver, from the forest.
    const std::string ext = file_extension(a->out);
    const bool direct = a->drv.driver.empty() && (a->out == "-" || ext == "png" || ext == "ppm");
    if (a->method.empty()) a->method = direct ? "rt" : "ctm";
    if (!direct) return render_through_driver(*a);
    const RenderMethod* method = find_render_method(a->method);
    if (!method) throw InputError("--method: unknown method \"" + a->method + "\" (see render --help)");
    const LoadedScene loaded = import::load_scene_or_structure(a->scene, a->format);
    if (!a->quiet)
      for (const std::string& w : loaded.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    const Scene& scene = loaded.scene;
    RenderRequest req;
    req.width = scene.width;
    req.height = scene.height;
    if (!a->size.empty()) {
      parse_size(a->size, "--size", req.width, req.height);
      check_aspect(scene.width, scene.height, req.width, req.height, "--size");
    }
    req.spp = a->spp;
    req.max_depth = a->depth;
    req.threads = a->threads;
    req.progress = !a->quiet;
    const RasterFormat format = a->out == "-" ? RasterFormat::kPpm : raster_format_for(a->out);
    auto writer = RasterWriter::open(format, a->out, req.width, req.height, a->bit_depth);
    if (a->tol > 0) req.tol = a->tol * 2 * Camera(scene).half_height();
    req.order = a->order;
    req.z = a->z;
    method->render(scene, req, *writer);
    writer->finish();
    return 0;
  };
}

}  // namespace catoptric::cli
