// What every section of the bench report (docs/bench/README.md) reads: the runs, looked up by
// section, scene, curve and x, and the number formats of the tables. One file per section
// writes it: report_headlines.cpp, report_table91.cpp, report_accuracy.cpp,
// report_stability.cpp (with the notes and the CSV); bench_report.cpp puts them in order.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "report/bench_suite.hpp"

namespace catoptric::bench {

// printf-style formatting of one number.
std::string f(const char* format, double v);
std::string secs(double s);  // CPU seconds with the digits a table needs
std::string mb(long kb);     // kilobytes as MB, one decimal

// Writes a file of the report (a temporary renamed into place).
void write_report_file(const std::string& path, const std::string& text);

// Least-squares slope of y against x (NaN for fewer than two points).
double slope(const std::vector<std::pair<double, double>>& points);

class ReportData {
 public:
  explicit ReportData(const BenchReportInput& in) : in(in), config(*in.config) {}

  const BenchReportInput& in;
  const BenchConfig& config;

  bool has(const std::string& section) const;
  // The runs of a section, optionally of one scene and one curve, in run order.
  std::vector<const BenchRun*> select(const std::string& section, const std::string& scene = "",
                                      const std::string& curve = "") const;
  const BenchRun* point(const std::string& section, const std::string& curve, double x) const;
  std::vector<std::string> curves(const std::string& section) const;  // in order of first run
  std::vector<std::string> scenes(const std::string& section) const;  // in order of first run
  std::vector<double> xs(const std::string& section) const;           // sorted
  std::string colour_of(const std::string& curve) const;
  bool registered(const std::string& method) const;
  const BenchRun* cheapest_meeting_bar(const std::string& scene, const std::string& curve) const;
  // A curve of a method's non-default variant (drawn dashed), e.g. "mpa thesis order".
  bool is_variant_curve(const std::string& curve) const;

  // Over the points with x >= x_min.
  double loglog_slope(const std::string& section, const std::string& curve, double x_min = 0) const;
  double growth_per_level(const std::string& curve) const;
  // "`rt` 1.23, `ctm` n/a, ..." over the curves of a section.
  template <class Fn>
  std::string per_curve(const std::string& section, Fn value, const char* prefix) const;
};

// The report's sections, in the order bench_report.cpp writes them.
void write_header(const ReportData& d, std::ostringstream& md);
void write_headlines(const ReportData& d, std::ostringstream& md);
void write_table91(const ReportData& d, std::ostringstream& md);   // and its charts
void write_accuracy(const ReportData& d, std::ostringstream& md);  // and its charts
void write_stability(const ReportData& d, std::ostringstream& md);
void write_pov_notes(const ReportData& d, std::ostringstream& md);
void write_file_notes(std::ostringstream& md);
std::string results_csv(const ReportData& d);

template <class Fn>
std::string ReportData::per_curve(const std::string& section, Fn value, const char* prefix) const {
  std::string out;
  for (const std::string& c : curves(section)) {
    const double v = value(c);
    out += (out.empty() ? "`" : ", `") + c + "` " +
           (std::isfinite(v) ? prefix + f("%.2f", v) : std::string("n/a"));
  }
  return out;
}

}  // namespace catoptric::bench
