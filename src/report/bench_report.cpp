// docs/bench/README.md, its SVG charts and results.csv from the bench's runs: the sections in
// order (each written by its own file, report_data.hpp lists them).
#include <filesystem>
#include <sstream>

#include "report/bench_suite.hpp"
#include "report/report_data.hpp"

namespace catoptric::bench {

void write_bench_report(const BenchReportInput& input) {
  const ReportData d(input);
  std::filesystem::create_directories(d.config.out_dir);
  std::ostringstream md;
  write_header(d, md);
  write_headlines(d, md);
  if (d.has("n") || d.has("d") || d.has("R") || d.has("samples")) write_table91(d, md);
  if (d.has("accuracy")) write_accuracy(d, md);
  if (d.has("stability")) write_stability(d, md);
  write_pov_notes(d, md);
  write_file_notes(md);
  write_report_file(d.config.out_dir + "/README.md", md.str());
  write_report_file(d.config.out_dir + "/results.csv", results_csv(d));
}

}  // namespace catoptric::bench
