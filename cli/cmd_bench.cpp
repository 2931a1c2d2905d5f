// `catoptric bench [--out docs/bench] [--quick]`: the benchmark report (src/report/bench_suite.hpp).
#include <sstream>

#include "report/bench_suite.hpp"
#include "cli/commands.hpp"
#include "methods/method.hpp"
#include "core/error.hpp"

namespace catoptric::cli {
namespace {

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> v;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) v.push_back(item);
  return v;
}

}  // namespace

Action add_bench(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "bench",
      "Measure every rendering method and POV-Ray (time, peak memory, accuracy, stability) and "
      "write the report with SVG charts (docs/bench/README.md)");
  struct Args {
    bench::BenchConfig c;
    std::string only, scenes, cases, methods;
    bool no_pov = false, quiet = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--out", a->c.out_dir, "Report directory")->capture_default_str();
  cmd->add_flag("--quick", a->c.quick,
                "Small sizes and fewer points: every figure in a few minutes");
  cmd->add_option("--only", a->only,
                  "Sections to run, comma-separated: n,d,R,samples,accuracy,stability (default: all)");
  cmd->add_option("--scenes", a->scenes,
                  "Accuracy scenes, comma-separated sample names (default: "
                  "two-spheres,five-balls,phong-pair,orthographic)");
  cmd->add_option("--cases", a->cases,
                  "Stability cases, comma-separated (default: all; names in the report)");
  cmd->add_option("--methods", a->methods,
                  "Methods, comma-separated (default: every registered one)");
  cmd->add_option("--size", a->c.size,
                  "Accuracy size, larger side in pixels (default 512, quick 160)")
      ->check(CLI::Range(8, 8192));
  cmd->add_option("--stability-size", a->c.stability_size,
                  "Stability size, larger side (default 256, quick 96)")
      ->check(CLI::Range(8, 8192));
  cmd->add_option("--jobs", a->c.jobs, "Child processes at a time")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--threads", a->c.threads, "--threads of each child (and POV-Ray's +WT)")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  cmd->add_option("--timeout", a->c.timeout_s,
                  "Seconds before a child is killed (default 300, quick 60)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--samples", a->c.samples_dir, "Directory of the sample scenes")
      ->capture_default_str();
  cmd->add_flag("--no-pov", a->no_pov, "Leave POV-Ray out even when installed");
  cmd->add_flag("--keep-temp", a->c.keep_temp, "Keep the temporary scenes, pictures and logs");
  cmd->add_flag("-q,--quiet", a->quiet, "No progress on stderr");
  cmd->footer(
      "Every measurement is a child process (this binary's `render`, or `povray`), so each peak "
      "memory is its own. Exit codes: 0 report written (failed runs are reported in it), 2 bad "
      "options, 1 internal error.");
  return [a, cmd]() {
    bench::BenchConfig& c = a->c;
    for (const RenderMethod& m : render_methods()) c.methods.push_back(m.name);
    if (!a->methods.empty()) {
      const std::vector<std::string> want = split_list(a->methods);
      for (const std::string& m : want)
        if (!find_render_method(m)) throw InputError("--methods: unknown method \"" + m + "\"");
      c.methods = want;
    }
    for (const std::string& s : split_list(a->only)) c.sections.insert(s);
    c.scenes = split_list(a->scenes);
    c.stability_cases = split_list(a->cases);
    c.pov = !a->no_pov;
    c.progress = !a->quiet;
    std::string line = "catoptric bench";
    for (const std::string& part : {std::string(c.quick ? " --quick" : ""),
                                    c.out_dir != "docs/bench" ? " --out " + c.out_dir : "",
                                    a->only.empty() ? "" : " --only " + a->only,
                                    a->scenes.empty() ? "" : " --scenes " + a->scenes})
      line += part;
    c.command_line = line;
    (void)cmd;
    return bench::run_bench(c);
  };
}

}  // namespace catoptric::cli
