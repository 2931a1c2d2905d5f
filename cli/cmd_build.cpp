// `catoptric build SCENE -o F.cpf`: the CTM's forest, written to a .cpf file.
#include <cmath>
#include <cstdio>

#include "cli/commands.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "region/prune_budget.hpp"
#include "methods/ctm/ctm_build.hpp"
#include "methods/ctm/forest_convert.hpp"
#include "forest/file/forest_file.hpp"
#include "scene/camera.hpp"
#include "import/scene_or_structure.hpp"
#include "scene/scene_load.hpp"

namespace catoptric::cli {
namespace {
struct BuildArgs {
  std::string scene, out, format, size;
  double tol = 0, min_area = 1.0, prune_budget = kDefaultPruneBudget * 255;
  int limb_samples = 4;
  double sample_below = kSampleBelowPixels;
  size_t measure_below = kMeasureBelowPixels;
  size_t lattice_cells = kDefaultLatticeCells;
  int depth = -1, threads = 0;
  bool quiet = false;
};
}  // namespace

void print_ctm_stats(const CtmResult& r, std::FILE* to) {
  std::fprintf(to, "level  possible  culled  measured  traced  built  empty  pruned(area)  pruned(contribution)  cells  unresolved  estimated  sampled  lattice\n");
  for (size_t l = 0; l < r.levels.size(); ++l) {
    const CtmLevelStats& s = r.levels[l];
    std::fprintf(to, "%5zu  %8zu  %6zu  %8zu  %6zu  %5zu  %5zu  %12zu  %20zu  %5zu  %10zu  %9zu  %7zu  %7zu\n", l,
                 s.possible, s.culled, s.measured, s.candidates, s.built, s.empty, s.pruned_area, s.pruned_contribution,
                 s.cells, s.unresolved, s.estimated, s.sampled, s.lattice);
  }
  std::fprintf(to, "%zu nodes in %.3f s (%.3f s of thread time searching and tracing contours)\n", r.nodes.size(), r.seconds, r.trace_seconds);
}

Action add_build(CLI::App& app) {
  auto* cmd = app.add_subcommand("build", "Build the forest of visible patches (CTM) and write it to a .cpf file");
  auto a = std::make_shared<BuildArgs>();
  cmd->add_option("SCENE", a->scene, "Scene file (JSON), or - for stdin; or a structure file (.pdb .cif .xyz .sdf ..., or .cif.gz and the like: imported with import's defaults)")->required();
  add_format_option(cmd, a->format);
  cmd->add_option("-o,--output", a->out, "Forest file to write (.cpf), - for stdout")->required();
  cmd->add_option("--tol", a->tol, "Geometric tolerance as a fraction of the image height (default: a quarter pixel of the scene's image size, or of 256 rows if it is smaller)")->check(CLI::PositiveNumber);
  cmd->add_option("--size", a->size, "WxH: build for drawing at this size: traced to a quarter of the finer of its pixel and the scene's (unless --tol), and pruned, searched and estimated in its pixels (as render --size does)");
  cmd->add_option("--depth", a->depth, "Levels of reflection (overrides max_depth)")->check(CLI::Range(0, 16));
  cmd->add_option("--min-area", a->min_area, "Prune visible regions smaller than this many output pixels (the --size pixel, or 4 x tol)")->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->add_option("--limb-samples", a->limb_samples, "N: open leaves of the cell search are sampled N x N and given their measured colour where it matters (limb estimates, docs/ctm.md); 0: none")->check(CLI::Range(0, 16))->capture_default_str();
  cmd->add_option("--prune-budget", a->prune_budget, "Grey levels (of 255) that regions left out for their size may change any one output pixel by, summed (docs/stability.md)")->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->add_option("--sample-below", a->sample_below, "A reflection smaller than this many output pixels is sampled for what it reflects (as a limb estimate) instead of searched; 0: none")->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->add_option("--measure-below", a->measure_below, "A reflection the cell search sees in at most this many output pixels is sampled per pixel (as a limb estimate) instead of traced; 0: every one traced")->capture_default_str();
  cmd->add_option("--threads", a->threads, "Worker threads (0: all cores)")->check(CLI::Range(0, 1024));
  cmd->add_flag("-q,--quiet", a->quiet, "No progress or statistics on stderr");
  cmd->add_option("--lattice-cells", a->lattice_cells, "Cells a loop may take on the contour tracer's lattice, where its smooth walk cannot go on; 0: no lattice. A region no walk can trace stops the build (exit 1, naming its string)")->capture_default_str();
  return [a]() {
    const LoadedScene loaded = import::load_scene_or_structure(a->scene, a->format);
    if (!a->quiet)
      for (const std::string& w : loaded.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    const Scene& scene = loaded.scene;
    CtmOptions opt;
    if (a->tol > 0) opt.tol = a->tol * 2 * Camera(scene).half_height();
    if (!a->size.empty()) {
      int w = 0, h = 0;
      parse_size(a->size, "--size", w, h);
      fit_to_output(opt, scene, w, h);
    }
    opt.max_depth = a->depth;
    opt.min_area_px = a->min_area;
    opt.prune_budget = a->prune_budget / 255;
    opt.estimate_samples = a->limb_samples;
    opt.lattice_cells = a->lattice_cells;
    opt.sample_below_px = a->sample_below;
    opt.measure_below_px = a->measure_below;
    opt.threads = a->threads;
    opt.progress = !a->quiet;
    const CtmResult ctm = naming_the_scene(a->scene, [&] { return ctm_build(scene, opt); });
    {
      // The forest's conversion and file take a third of a protein's build again.
      Progress progress("forest", 2, !a->quiet);
      const forest::Forest f = ctm_to_forest(scene, ctm, a->threads, ForestUse::kFile);
      progress.update(1);
      forest::write_forest_file(f, a->out, a->threads);
      progress.finish();
    }
    if (!a->quiet) print_ctm_stats(ctm, stderr);
    return 0;
  };
}

}  // namespace catoptric::cli
