// `catoptric accuracy SCENE`: a method's picture against the reference ray tracer with 16 x 16
// samples (or --ref-spp), printed as the accuracy bars are stated.
#include <cstdio>

#include <algorithm>
#include <cmath>

#include "cli/commands.hpp"
#include "cli/driver_options.hpp"
#include "core/error.hpp"
#include "methods/method.hpp"
#include "raster/image_compare.hpp"
#include "scene/camera.hpp"
#include "import/scene_or_structure.hpp"
#include "scene/scene_load.hpp"

namespace catoptric::cli {
namespace {
struct AccuracyArgs {
  std::string scene, format, method = "ctm", size = "512", diff;
  std::map<std::string, std::string> variants;  // the methods' own options
  int ref_spp = 16, spp = 4, depth = -1, threads = 0;
  double tol = 0;
  bool quiet = false;
};
}  // namespace

// Renders `method` of the scene into an in-memory image (shared with the bench command).
Image render_in_memory(const Scene& scene, const std::string& method, const RenderRequest& req, double tol) {
  Image img(req.width, req.height);
  const RenderMethod* m = find_render_method(method);
  if (!m) throw InputError("--method: unknown method \"" + method + "\"");
  RenderRequest r = req;
  if (tol > 0) r.tol = tol * 2 * Camera(scene).half_height();
  m->render(scene, r, img);
  return img;
}

Action add_accuracy(CLI::App& app) {
  auto* cmd = app.add_subcommand("accuracy", "Compare a method's picture with the reference ray tracer (rt, 16 x 16 samples)");
  auto a = std::make_shared<AccuracyArgs>();
  cmd->add_option("SCENE", a->scene, "Scene file, or a structure file (.pdb .cif .xyz .sdf ..., or .cif.gz and the like: imported with import's defaults)")->required();
  add_format_option(cmd, a->format);
  cmd->add_option("--method", a->method, "Method to check (ctm, rt, ...)")->capture_default_str();
  cmd->add_option("--size", a->size, "Square-ish size: the larger side in pixels, or WxH")->capture_default_str();
  cmd->add_option("--ref-spp", a->ref_spp, "Reference samples: N x N per pixel")->check(CLI::Range(1, 64))->capture_default_str();
  cmd->add_option("--spp", a->spp, "Samples of the checked method when it samples (rt)")->check(CLI::Range(1, 64))->capture_default_str();
  cmd->add_option("--depth", a->depth, "Levels of reflection")->check(CLI::Range(0, 16));
  cmd->add_option("--tol", a->tol, "ctm/mpa/spa tolerance, fraction of the image height")->check(CLI::PositiveNumber);
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores)")->check(CLI::Range(0, 1024));
  add_method_options(cmd, a->variants);
  cmd->add_option(
      "--diff", a->diff,
      "Also write |method - reference| x 8 as an image (.png, .ppm or another raster driver's)");
  cmd->add_flag("-q,--quiet", a->quiet, "No progress line");
  return [a]() {
    const Scene scene = import::load_scene_or_structure(a->scene, a->format).scene;
    RenderRequest req;
    if (a->size.find_first_of("xX") != std::string::npos) {
      parse_size(a->size, "--size", req.width, req.height);
      check_aspect(scene.width, scene.height, req.width, req.height, "--size");
    } else {
      const int n = std::stoi(a->size);
      if (n < 1) throw InputError("--size: must be >= 1");
      if (scene.width >= scene.height) {
        req.width = n;
        req.height = std::max(1, int(std::lround(double(n) * scene.height / scene.width)));
      } else {
        req.height = n;
        req.width = std::max(1, int(std::lround(double(n) * scene.width / scene.height)));
      }
    }
    req.max_depth = a->depth;
    req.threads = a->threads;
    req.variants = a->variants;
    req.progress = !a->quiet;
    RenderRequest ref = req;
    ref.spp = a->ref_spp;
    const Image reference = render_in_memory(scene, reference_method().name, ref, 0);
    req.spp = a->spp;
    const Image img = naming_the_scene(a->scene, [&] { return render_in_memory(scene, a->method, req, a->tol); });
    const ImageDiff d = compare_images(img, reference);
    if (!a->diff.empty()) {
      Image out(img.width, img.height);
      for (size_t k = 0; k < out.rgb.size(); ++k)
        out.rgb[k] = 8 * std::fabs(std::clamp(img.rgb[k], 0.0, 1.0) - std::clamp(reference.rgb[k], 0.0, 1.0));
      OutputFile file(a->diff);
      const auto w =
          open_raster_output(DriverArgs{}, drivers::DriverOptions{}, out.width, out.height, file);
      w->rows(0, out.height, out.rgb.data());
      w->finish();
      file.commit();
    }
    std::printf("%s: %s at %dx%d against rt --spp %d: %s: %s\n", a->scene.c_str(), a->method.c_str(), req.width,
                req.height, a->ref_spp, d.summary().c_str(), d.meets_bar() ? "meets the bar" : "MISSES the bar");
    return 0;
  };
}

}  // namespace catoptric::cli
