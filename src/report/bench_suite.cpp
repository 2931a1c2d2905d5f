// The bench's plan (which child runs, with which knobs) and its execution; the report is
// written by bench_report.cpp.
#include "report/bench_suite.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.hpp"
#include "import/scene_or_structure.hpp"
#include "io/output_file.hpp"
#include "methods/method.hpp"
#include "raster/png_read.hpp"
#include "report/bench_compare.hpp"
#include "report/bench_scenes.hpp"
#include "scene/pov_export.hpp"
#include "scene/random_scene.hpp"
#include "scene/scene_load.hpp"

namespace catoptric::bench {
namespace {

namespace fs = std::filesystem;

// A sample scene by name, or a structure file's sample (a name with its extension) imported.
Scene sample_scene(const std::string& samples, const std::string& name) {
  if (fs::path(name).has_extension())
    return import::load_scene_or_structure(samples + "/" + name).scene;
  return load_scene_file(samples + "/" + name + ".json").scene;
}

// Size with the larger side `n` and the scene's aspect.
void fit_size(const Scene& s, int n, int& w, int& h) {
  if (s.width >= s.height) {
    w = n;
    h = std::max(1, int(std::lround(double(n) * s.height / s.width)));
  } else {
    h = n;
    w = std::max(1, int(std::lround(double(n) * s.width / s.height)));
  }
}

// ---- methods and their knobs ---------------------------------------------------------------

// The registry's knob of a method (what its accuracy curve sweeps).
MethodKnob knob_kind(const std::string& method) {
  const RenderMethod* m = find_render_method(method);
  return m ? m->knob : MethodKnob::kNone;
}

// A method's curves: its default, then one per other variant of each of its own options (from
// the registry): the curve name and the extra options selecting it.
std::vector<std::pair<std::string, std::vector<std::string>>> variants(const std::string& m) {
  std::vector<std::pair<std::string, std::vector<std::string>>> v = {{m, {}}};
  if (const RenderMethod* method = find_render_method(m))
    for (const MethodOption& o : method->options)
      for (size_t k = 1; k < o.variants.size(); ++k)
        v.push_back({m + " " + o.variants[k] + " " + o.name, {"--" + o.name, o.variants[k]}});
  return v;
}

std::string fraction_text(double k) {
  if (k >= 1) return std::to_string(int(std::lround(k)));
  return "1/" + std::to_string(int(std::lround(1 / k)));
}

// ---- the plan ------------------------------------------------------------------------------

class Planner {
 public:
  Planner(const BenchConfig& c, const std::string& tmp, bool pov) : c_(c), tmp_(tmp), pov_(pov) {}

  std::vector<BenchRun> runs;

  bool wants(const std::string& section) const {
    return c_.sections.empty() || c_.sections.count(section);
  }

  // Writes the scene (and its POV-Ray file for `depth`) once; returns the JSON path.
  std::string scene_file(const std::string& id, const Scene& s) {
    auto it = scene_files_.find(id);
    if (it != scene_files_.end()) return it->second;
    const std::string path = tmp_ + "/" + slug(id) + ".json";
    write_text(path, scene_to_json(s));
    scenes_[id] = s;
    return scene_files_[id] = path;
  }

  std::string pov_file(const std::string& id, int depth) {
    const std::string path = tmp_ + "/" + slug(id) + "-d" + std::to_string(depth) + ".pov";
    if (!fs::exists(path)) write_text(path, pov_scene_text(scenes_.at(id), depth));
    return path;
  }

  static BenchRun new_run(const std::string& section, const std::string& id,
                          const std::string& method, const std::string& curve,
                          const std::string& knob, double x, int w, int h, int depth) {
    BenchRun r;
    r.section = section;
    r.scene = id;
    r.method = method;
    r.curve = curve;
    r.knob = knob;
    r.x = x;
    r.width = w;
    r.height = h;
    r.depth = depth;
    return r;
  }

  // A run of a catoptric method. `image`: write a 16-bit PNG (for comparison) or not.
  BenchRun& add_method(const std::string& section, const std::string& id, const Scene& s,
                       const std::string& method, const std::string& curve,
                       std::vector<std::string> extra, const std::string& knob, double x, int w,
                       int h, int depth, bool image) {
    const std::string json = scene_file(id, s);
    BenchRun r = new_run(section, id, method, curve, knob, x, w, h, depth);
    const std::string base = tmp_ + "/run" + std::to_string(runs.size());
    r.spec.argv = {c_.catoptric,
                   "render",
                   json,
                   "--method",
                   method,
                   "--size",
                   std::to_string(w) + "x" + std::to_string(h),
                   "--depth",
                   std::to_string(depth),
                   "--threads",
                   std::to_string(c_.threads),
                   "-q"};
    for (std::string& e : extra) r.spec.argv.push_back(std::move(e));
    if (image) {
      r.image = base + ".png";
      r.spec.argv.insert(r.spec.argv.end(), {"-o", r.image, "--bit-depth", "16"});
    } else {
      r.spec.argv.insert(r.spec.argv.end(), {"-o", "-"});  // PPM to /dev/null
    }
    r.spec.stderr_path = base + ".err";
    r.spec.timeout_s = timeout();
    runs.push_back(std::move(r));
    return runs.back();
  }

  BenchRun& add_pov(const std::string& section, const std::string& id, const Scene& s,
                    const PovAntialias& aa, double x, int w, int h, int depth, bool image) {
    scene_file(id, s);
    BenchRun r = new_run(section, id, "pov", "POV-Ray", aa.label(), x, w, h, depth);
    const std::string base = tmp_ + "/run" + std::to_string(runs.size());
    r.image = image ? base + ".png" : "";
    r.spec.argv = {"povray"};
    for (std::string& a : pov_render_args(pov_file(id, depth), image ? r.image : base + ".png", w,
                                          h, aa, c_.threads))
      r.spec.argv.push_back(std::move(a));
    if (!image) r.spec.argv.push_back("-F");  // no output file: the render alone
    r.spec.stdout_path = base + ".out";
    r.spec.stderr_path = base + ".err";
    r.spec.timeout_s = timeout();
    runs.push_back(std::move(r));
    return runs.back();
  }

  // The reference (rt) with 16 x 16 samples, once per scene, size and depth.
  std::string reference(const std::string& id, const Scene& s, int w, int h, int depth) {
    const std::string key =
        id + "@" + std::to_string(w) + "x" + std::to_string(h) + "d" + std::to_string(depth);
    auto it = refs_.find(key);
    if (it != refs_.end()) return it->second;
    const std::string& rt = reference_method().name;
    BenchRun& r = add_method("ref", id, s, rt, rt + " --spp 16", {"--spp", "16"}, "spp 16", 16, w,
                             h, depth, true);
    r.spec.timeout_s = 4 * timeout();
    return refs_[key] = r.image;
  }

  double timeout() const { return c_.timeout_s > 0 ? c_.timeout_s : (c_.quick ? 60 : 300); }

  // One timing run per method (and POV-Ray) at its default setting.
  void timing_point(const std::string& section, const std::string& id, const Scene& s, double x,
                    int w, int h, int depth) {
    for (const std::string& m : c_.methods)
      add_method(section, id, s, m, m, {}, "default", x, w, h, depth, false);
    if (pov_) add_pov(section, id, s, PovAntialias{}, x, w, h, depth, false);
  }

  void plan_sweeps() {
    const bool q = c_.quick;
    if (wants("n")) {
      for (int n : q ? std::vector<int>{2, 4, 8} : std::vector<int>{2, 4, 8, 16, 32, 100, 316, 1000}) {
        RandomSceneOptions o;
        o.spheres = n;
        o.max_depth = 2;
        o.width = o.height = q ? 128 : 512;
        const Scene s = random_scene(1000 + uint64_t(n), o);
        timing_point("n", "random-" + std::to_string(n), s, n, o.width, o.height, 2);
      }
    }
    const Scene five = sample_scene(c_.samples_dir, "five-balls");
    if (wants("d")) {
      const int size = q ? 128 : 512;
      for (int d = 1; d <= (q ? 3 : 6); ++d)
        timing_point("d", "five-balls", five, d, size, size, d);
    }
    if (wants("R")) {
      for (int r :
           q ? std::vector<int>{128, 256, 512} : std::vector<int>{256, 512, 1024, 2048, 4096}) {
        timing_point("R", "five-balls", five, r, r, r, five.max_depth);
        // The ray tracers anti-aliased as far as the accuracy charts show they need on
        // five-balls, to set against the CTM's exact coverage at the same R.
        const std::string& rt = reference_method().name;
        if (std::find(c_.methods.begin(), c_.methods.end(), rt) != c_.methods.end())
          add_method("R", "five-balls", five, rt, rt + " spp 4", {"--spp", "4"}, "spp 4", r, r, r,
                     five.max_depth, false);
        if (pov_) {
          BenchRun& p =
              add_pov("R", "five-balls", five, {1, 3, 0.0}, r, r, r, five.max_depth, false);
          p.curve = "POV-Ray AM1 R3";
        }
      }
    }
    // The floor of every time: a child that loads five-balls and renders 8 x 8 pixels.
    if (wants("R") || wants("n") || wants("d")) {
      add_method("floor", "five-balls", five, reference_method().name, reference_method().name, {},
                 "8 x 8", 8, 8, 8, five.max_depth, false);
      if (pov_)
        add_pov("floor", "five-balls", five, PovAntialias{}, 8, 8, 8, five.max_depth, false);
    }
  }

  // Every sample at 512 px (the larger side) through every method at its default, and rt at
  // 4 x 4 samples (the ray tracer anti-aliased as far as the bar needs): issue 11's comparison,
  // ratios taken from the same run.
  void plan_samples() {
    if (!wants("samples")) return;
    const int side = c_.quick ? 160 : 512;
    double x = 0;
    for (const char* name : kBenchSamples) {
      const Scene s = sample_scene(c_.samples_dir, name);
      const int w = s.width >= s.height ? side : int(std::lround(double(side) * s.width / s.height));
      const int h = s.width >= s.height ? int(std::lround(double(side) * s.height / s.width)) : side;
      timing_point("samples", name, s, x, w, h, s.max_depth);
      const std::string& rt = reference_method().name;
      if (std::find(c_.methods.begin(), c_.methods.end(), rt) != c_.methods.end())
        add_method("samples", name, s, rt, rt + " spp 4", {"--spp", "4"}, "spp 4", x, w, h, s.max_depth, false);
      ++x;
    }
  }

  void plan_accuracy() {
    if (!wants("accuracy")) return;
    const bool q = c_.quick;
    std::vector<std::string> names = c_.scenes;
    if (names.empty()) names = {"two-spheres", "five-balls", "phong-pair", "orthographic"};
    const int size = c_.size > 0 ? c_.size : (q ? 160 : 512);
    const std::vector<int> spps = q ? std::vector<int>{1, 2, 4} : std::vector<int>{1, 2, 4, 8};
    // Tolerances in pixels of the output (1 px = 1/size of the image height at a square size).
    const std::vector<double> tols_px =
        q ? std::vector<double>{1, 0.25} : std::vector<double>{1, 0.5, 0.25, 0.125, 0.0625};
    std::vector<PovAntialias> aas = {PovAntialias{}};
    for (int depth : q ? std::vector<int>{3} : std::vector<int>{2, 3, 4})
      aas.push_back({1, depth, 0.0});
    for (int depth : q ? std::vector<int>{3} : std::vector<int>{2, 3, 4})
      aas.push_back({2, depth, 0.0});
    for (const std::string& name : names) {
      const Scene s = sample_scene(c_.samples_dir, name);
      int w, h;
      fit_size(s, size, w, h);
      const std::string ref = reference(name, s, w, h, s.max_depth);
      for (const std::string& m : c_.methods) {
        for (auto& [curve, extra] : variants(m)) {
          const MethodKnob k = knob_kind(m);
          if (k == MethodKnob::kSpp) {
            for (int spp : spps) {
              std::vector<std::string> e = extra;
              e.insert(e.end(), {"--spp", std::to_string(spp)});
              add_method("accuracy", name, s, m, curve, e, "spp " + std::to_string(spp), spp, w, h,
                         s.max_depth, true)
                  .reference = ref;
            }
          } else if (k == MethodKnob::kTol) {
            for (double t : tols_px) {
              std::vector<std::string> e = extra;
              char tol[40];
              std::snprintf(tol, sizeof tol, "%.10g", t / h);
              e.insert(e.end(), {"--tol", tol});
              add_method("accuracy", name, s, m, curve, e, "tol " + fraction_text(t) + " px", t, w,
                         h, s.max_depth, true)
                  .reference = ref;
            }
          } else {
            add_method("accuracy", name, s, m, curve, extra, "default", 0, w, h, s.max_depth, true)
                .reference = ref;
          }
        }
      }
      if (pov_)
        for (const PovAntialias& aa : aas) {
          // Two curves: the centre ray plus a grid (AM1), and corner subdivision (AM2).
          BenchRun& r = add_pov("accuracy", name, s, aa, aa.method == 0 ? 1 : aa.depth, w, h,
                                s.max_depth, true);
          r.reference = ref;
          if (aa.method == 2) r.curve = "POV-Ray AM2";
        }
    }
  }

  void plan_stability() {
    if (!wants("stability")) return;
    const int size = c_.stability_size > 0 ? c_.stability_size : (c_.quick ? 96 : 256);
    for (const StabilityScene& st : stability_scenes(c_.samples_dir)) {
      if (!c_.stability_cases.empty() &&
          std::find(c_.stability_cases.begin(), c_.stability_cases.end(), st.name) ==
              c_.stability_cases.end())
        continue;
      int w, h;
      fit_size(st.scene, size, w, h);
      const int d = st.scene.max_depth;
      const std::string ref = reference(st.name, st.scene, w, h, d);
      stability_what_[st.name] = st.what;
      for (const std::string& m : c_.methods)
        for (auto& [curve, extra] : variants(m)) {
          std::vector<std::string> e = extra;
          std::string knob = "default";
          if (knob_kind(m) == MethodKnob::kSpp) {
            e.insert(e.end(), {"--spp", "8"});
            knob = "spp 8";
          }
          add_method("stability", st.name, st.scene, m, curve, e, knob, 0, w, h, d, true)
              .reference = ref;
        }
      if (pov_)
        add_pov("stability", st.name, st.scene, {2, 3, 0.0}, 0, w, h, d, true).reference = ref;
    }
  }

  const std::map<std::string, std::string>& stability_what() const { return stability_what_; }

 private:
  static std::string slug(const std::string& id) {
    std::string s;
    for (char ch : id) s += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '-';
    return s;
  }
  static void write_text(const std::string& path, const std::string& text) {
    std::ofstream f(path);
    f << text;
    if (!f) throw std::runtime_error(path + ": cannot write");
  }

  const BenchConfig& c_;
  std::string tmp_;
  bool pov_;
  std::map<std::string, std::string> scene_files_, refs_, stability_what_;
  std::map<std::string, Scene> scenes_;
};

struct Progress {
  const std::vector<BenchRun>* runs;
  size_t done = 0;
  bool on = true;
  std::chrono::steady_clock::time_point start;
};

void report_progress(void* ctx, size_t index, const ChildResult& r) {
  auto* p = static_cast<Progress*>(ctx);
  ++p->done;
  if (!p->on) return;
  const BenchRun& run = (*p->runs)[index];
  const double t =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - p->start).count();
  std::fprintf(stderr,
               "bench [%zu/%zu %4.0fs] %-9s %-18s %-15s %-12s %dx%d d%d: %s, %.2f s cpu, %.1f MB\n",
               p->done, p->runs->size(), t, run.section.c_str(), run.scene.c_str(),
               run.curve.c_str(), run.knob.c_str(), run.width, run.height, run.depth,
               r.status().c_str(), r.cpu_s, r.max_rss_kb / 1024.0);
}

std::string now_text() {
  const std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
  return buf;
}

std::string machine_text() {
  double load[3] = {0, 0, 0};
  std::ifstream f("/proc/loadavg");
  f >> load[0] >> load[1] >> load[2];
  char buf[160];
  std::snprintf(buf, sizeof buf, "%u cores, load average %.1f",
                std::max(1u, unsigned(sysconf(_SC_NPROCESSORS_ONLN))), load[0]);
  return buf;
}

std::string pov_version_text() {
  ChildSpec s;
  s.argv = {"povray", "--version"};
  const std::string tmp =
      fs::temp_directory_path() / ("catoptric-povver-" + std::to_string(getpid()));
  s.stderr_path = tmp;
  s.stdout_path = tmp + ".out";
  s.timeout_s = 20;
  run_child(s);
  std::string line, text;
  for (const std::string& p : {s.stderr_path, s.stdout_path}) {
    std::ifstream f(p);
    while (std::getline(f, line))
      if (text.empty() && line.find("POV-Ray") != std::string::npos) text = line;
    std::remove(p.c_str());
  }
  return text.empty() ? "POV-Ray (version unknown)" : text;
}

// Throws InputError for a section, samples folder or stability case that does not exist.
void check_config(const BenchConfig& c) {
  for (const std::string& s : c.sections)
    if (std::find(kSections.begin(), kSections.end(), s) == kSections.end())
      throw InputError("--only: unknown section \"" + s + "\" (n, d, R, samples, accuracy, stability)");
  if (!fs::exists(c.samples_dir + "/five-balls.json"))
    throw InputError("--samples: " + c.samples_dir +
                     ": no five-balls.json there (run from the source tree or pass --samples DIR)");
  if (!c.stability_cases.empty()) {
    std::vector<std::string> names;
    std::string known;
    for (const StabilityScene& st : stability_scenes(c.samples_dir)) {
      names.push_back(st.name);
      known += (known.empty() ? "" : ", ") + st.name;
    }
    for (const std::string& name : c.stability_cases)
      if (std::find(names.begin(), names.end(), name) == names.end())
        throw InputError("--cases: unknown stability case \"" + name + "\" (" + known + ")");
  }
}

}  // namespace

std::string stability_verdict(const BenchRun& r) {
  if (!r.result.ok()) return r.result.timed_out ? "timeout" : "failed (" + r.result.status() + ")";
  if (!r.has_diff) return "failed (" + (r.note.empty() ? std::string("no image") : r.note) + ")";
  if (r.diff.meets_bar()) return "accurate";
  if (r.diff.mean_abs > 4.0 / 255 || r.diff.within_4 < 0.9) return "wrong";
  return "degraded";
}

int run_bench(const BenchConfig& config) {
  BenchConfig c = config;
  check_config(c);
  if (c.catoptric.empty()) c.catoptric = self_executable();
  stop_children_on_signals();
  const auto t0 = std::chrono::steady_clock::now();
  const bool pov = c.pov && program_available("povray");
  if (c.pov && !pov && c.progress)
    std::fprintf(stderr,
                 "bench: povray not installed (scripts/setup-bench.sh): POV-Ray left out\n");

  std::string tmpl = (fs::temp_directory_path() / "catoptric-bench-XXXXXX").string();
  if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
  const std::string tmp = tmpl;
  struct Cleanup {
    std::string dir;
    bool keep;
    ~Cleanup() {
      std::error_code ec;
      if (!keep) fs::remove_all(dir, ec);
    }
  } cleanup{tmp, c.keep_temp};
  if (c.keep_temp && c.progress)
    std::fprintf(stderr, "bench: temporary files in %s\n", tmp.c_str());

  BenchReportInput in;
  in.config = &c;
  in.started = now_text();
  in.machine = machine_text();
  if (pov) in.pov_version = pov_version_text();

  Planner plan(c, tmp, pov);
  plan.plan_sweeps();
  plan.plan_samples();
  plan.plan_accuracy();
  plan.plan_stability();
  std::vector<ChildSpec> specs;
  for (const BenchRun& r : plan.runs) specs.push_back(r.spec);
  if (c.progress)
    std::fprintf(stderr, "bench: %zu runs, %d at a time, --threads %d each\n", specs.size(), c.jobs,
                 c.threads);
  Progress prog{&plan.runs, 0, c.progress, t0};
  const std::vector<ChildResult> results = run_children(specs, c.jobs, report_progress, &prog);
  in.runs = std::move(plan.runs);
  for (size_t k = 0; k < results.size(); ++k) in.runs[k].result = results[k];

  compare_with_references(in.runs);
  in.pov_point = pov_against_rt(in.runs);
  for (const BenchRun& r : in.runs)
    if (std::find(in.curves.begin(), in.curves.end(), r.curve) == in.curves.end() &&
        r.section != "ref")
      in.curves.push_back(r.curve);
  in.total_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  in.stability_what = plan.stability_what();
  write_bench_report(in);
  if (c.progress)
    std::fprintf(stderr, "bench: report written to %s/README.md in %.0f s\n", c.out_dir.c_str(),
                 in.total_wall_s);
  return 0;
}

}  // namespace catoptric::bench
