// `catoptric bench`: every rendering method of the registry and POV-Ray 3.7, measured as child
// processes (time, peak memory) against n, d and R (the thesis's Table 9.1), for speed against
// accuracy on the sample scenes, and over whole-scene versions of the stability suite; written
// as docs/bench/README.md with SVG charts and a CSV of every run.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "report/child_run.hpp"
#include "raster/image_compare.hpp"

namespace catoptric::bench {

// The samples the "samples" section times, in the report's order: a scene's name (NAME.json
// in the samples folder), or a structure file's name with its extension, imported with the
// importer's defaults as `catoptric render samples/3al1.pdb` does.
inline constexpr const char* kBenchSamples[] = {
    "two-spheres",  "five-balls",           "orthographic", "phong-pair",
    "kaleidoscope", "thesis-order-failure", "molecule",     "3al1.pdb"};

struct BenchConfig {
  std::string out_dir = "docs/bench";
  std::string samples_dir = "samples";
  std::string catoptric;             // the binary the children run (default: this one)
  std::vector<std::string> methods;  // registered methods, in registry order (rt first)
  bool quick = false;
  bool pov = true;                  // include POV-Ray when `povray` is installed
  int jobs = 2;                     // children at a time
  int threads = 1;                  // --threads of each child (and POV-Ray's +WT)
  int size = 0;                     // accuracy-chart size (larger side); 0: 512, quick 160
  int stability_size = 0;           // 0: 256, quick 96
  double timeout_s = 0;             // per child; 0: 300 s, quick 60 s
  std::set<std::string> sections;   // of kSections; empty: all
  std::vector<std::string> scenes;  // accuracy scenes (sample names); empty: the default four
  std::vector<std::string> stability_cases;  // case names (the report's); empty: all
  bool progress = true;
  bool keep_temp = false;
  std::string command_line;  // as typed, for the report
};

inline const std::vector<std::string> kSections = {"n", "d", "R", "samples", "accuracy", "stability"};

// Runs everything and writes the report; returns the exit code (0 also when some runs failed:
// failures are results). Throws InputError for bad configuration.
int run_bench(const BenchConfig& config);

// One measured child run and what was made of it (shared by the planner and the report).
struct BenchRun {
  std::string section;  // n, d, R, accuracy, stability, ref
  std::string scene;    // scene id: random-8, five-balls, near-touching, ...
  std::string method;   // registry name, or "pov"
  std::string curve;    // the series it belongs to: "rt", "mpa thesis order", "POV-Ray", ...
  std::string knob;     // "spp 4", "tol 1/4 px", "AM1 R3", "default"
  double x = 0;         // n, d or R for the sweeps; knob value for accuracy
  int width = 0, height = 0, depth = 0;
  std::string image;      // PNG written by the run ("" for timing-only runs)
  std::string reference;  // PNG to compare with ("" for none)
  ChildSpec spec;
  ChildResult result;
  bool has_diff = false;
  ImageDiff diff;
  std::string note;  // what went wrong reading or comparing
};

struct BenchReportInput {
  const BenchConfig* config;
  std::vector<BenchRun> runs;
  std::vector<std::string> curves;  // every curve name in order of first appearance
  std::string pov_version;          // "" when POV-Ray was not run
  std::map<std::string, std::string> stability_what;  // case -> description
  std::map<std::string, ImageDiff> pov_point;         // scene -> POV-Ray -A against rt --spp 1
  std::string started, machine;                       // date, "2 cores, load ..."
  double total_wall_s = 0;
};

// Writes README.md, the SVG charts and results.csv into config.out_dir.
void write_bench_report(const BenchReportInput& input);

// Verdict of a stability run: accurate, degraded, wrong, or the failure ("timeout", ...).
std::string stability_verdict(const BenchRun& run);

}  // namespace catoptric::bench
