#include <cstdio>

#include "cli/commands.hpp"
#include "pipeline/ctm_render.hpp"
#include "io/raster_writer.hpp"
#include "render/methods.hpp"
#include "scene/camera.hpp"
#include "scene/scene_load.hpp"
#include "util/error.hpp"

namespace catoptric::cli {
namespace {
struct RenderArgs {
  std::string scene, out, method = "rt", size;
  int spp = 1, depth = -1, threads = 0, bit_depth = 8;
  double tol = 0;
  bool quiet = false;
};
}  // namespace

Action add_render(CLI::App& app) {
  auto* cmd = app.add_subcommand("render", "Render a scene to an image file");
  auto a = std::make_shared<RenderArgs>();
  std::string methods;
  for (const RenderMethod& m : render_methods()) methods += "\n  " + m.name + ": " + m.summary;
  methods += "\n  ctm: curvilinear trapezoid method (seed ch. 8): forest of visible patches, exact area coverage";
  cmd->add_option("SCENE", a->scene, "Scene file (JSON, catoptric-scene/1), or - for stdin")->required();
  cmd->add_option("-o,--output", a->out, "Output file; its extension picks the type (.png, .ppm), - for stdout (PPM)")->required();
  cmd->add_option("--method", a->method, "Rendering method:" + methods)->capture_default_str();
  cmd->add_option("--size", a->size, "Raster size WxH (default: the scene's image size; must keep its aspect ratio)");
  cmd->add_option("--spp", a->spp, "N: N x N stratified samples per pixel (box filter)")->check(CLI::Range(1, 64))->capture_default_str();
  cmd->add_option("--depth", a->depth, "Levels of reflection (overrides the scene's max_depth)")->check(CLI::Range(0, 16));
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores)")->check(CLI::Range(0, 1024))->capture_default_str();
  cmd->add_option("--bit-depth", a->bit_depth, "Bits per channel: 8 or 16")->check(CLI::IsMember({8, 16}))->capture_default_str();
  cmd->add_option("--tol", a->tol, "ctm: geometric tolerance as a fraction of the image height (default: a quarter pixel of the scene's image)")->check(CLI::PositiveNumber);
  cmd->add_flag("-q,--quiet", a->quiet, "No progress line on stderr");
  return [a]() {
    const RenderMethod* method = find_render_method(a->method);
    if (!method && a->method != "ctm") throw InputError("--method: unknown method \"" + a->method + "\" (see render --help)");
    const LoadedScene loaded = load_scene_file(a->scene);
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
    if (method) {
      method->render(scene, req, *writer);
    } else {
      CtmOptions opt;
      if (a->tol > 0) opt.tol = a->tol * 2 * Camera(scene).half_height();
      render_ctm(scene, req, opt, *writer);
    }
    writer->finish();
    return 0;
  };
}

}  // namespace catoptric::cli
