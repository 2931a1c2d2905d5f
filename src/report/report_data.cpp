#include "report/report_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "io/output_file.hpp"
#include "report/svg_chart.hpp"

namespace catoptric::bench {

std::string f(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string secs(double s) {
  if (s < 0.1) return f("%.3f", s);
  if (s < 10) return f("%.2f", s);
  return f("%.1f", s);
}

std::string mb(long kb) {
  return f("%.1f", kb / 1024.0);
}

void write_report_file(const std::string& path, const std::string& text) {
  OutputFile out(path);
  out.write(text.data(), text.size());
  out.commit();
}

double slope(const std::vector<std::pair<double, double>>& p) {
  if (p.size() < 2) return NAN;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (auto [x, y] : p) {
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double n = double(p.size());
  const double den = n * sxx - sx * sx;
  return den == 0 ? NAN : (n * sxy - sx * sy) / den;
}

bool ReportData::has(const std::string& section) const {
  for (const BenchRun& r : in.runs)
    if (r.section == section) return true;
  return false;
}

std::vector<const BenchRun*> ReportData::select(const std::string& section,
                                                const std::string& scene,
                                                const std::string& curve) const {
  std::vector<const BenchRun*> v;
  for (const BenchRun& r : in.runs)
    if (r.section == section && (scene.empty() || r.scene == scene) &&
        (curve.empty() || r.curve == curve))
      v.push_back(&r);
  return v;
}

const BenchRun* ReportData::point(const std::string& section, const std::string& curve,
                                  double x) const {
  for (const BenchRun& r : in.runs)
    if (r.section == section && r.curve == curve && r.x == x) return &r;
  return nullptr;
}

std::vector<std::string> ReportData::curves(const std::string& section) const {
  std::vector<std::string> v;
  for (const std::string& c : in.curves)
    for (const BenchRun& r : in.runs)
      if (r.section == section && r.curve == c) {
        v.push_back(c);
        break;
      }
  return v;
}

std::vector<std::string> ReportData::scenes(const std::string& section) const {
  std::vector<std::string> v;
  for (const BenchRun& r : in.runs)
    if (r.section == section && std::find(v.begin(), v.end(), r.scene) == v.end())
      v.push_back(r.scene);
  return v;
}

std::vector<double> ReportData::xs(const std::string& section) const {
  std::vector<double> v;
  for (const BenchRun& r : in.runs)
    if (r.section == section && std::find(v.begin(), v.end(), r.x) == v.end()) v.push_back(r.x);
  std::sort(v.begin(), v.end());
  return v;
}

std::string ReportData::colour_of(const std::string& curve) const {
  const auto it = std::find(in.curves.begin(), in.curves.end(), curve);
  return chart_colour(size_t(it - in.curves.begin()));
}

bool ReportData::registered(const std::string& m) const {
  return std::find(config.methods.begin(), config.methods.end(), m) != config.methods.end();
}

const BenchRun* ReportData::cheapest_meeting_bar(const std::string& scene,
                                                 const std::string& curve) const {
  const BenchRun* best = nullptr;
  for (const BenchRun* r : select("accuracy", scene, curve))
    if (r->has_diff && r->diff.meets_bar() && (!best || r->result.cpu_s < best->result.cpu_s))
      best = r;
  return best;
}

bool ReportData::is_variant_curve(const std::string& curve) const {
  for (const BenchRun& r : in.runs)
    if (r.curve == curve) return r.method != "pov" && r.method != curve;
  return false;
}

double ReportData::loglog_slope(const std::string& section, const std::string& curve, double x_min) const {
  std::vector<std::pair<double, double>> p;
  for (const BenchRun* r : select(section, "", curve))
    if (r->result.ok() && r->result.cpu_s > 0 && r->x >= x_min)
      p.push_back({std::log(r->x), std::log(r->result.cpu_s)});
  return slope(p);
}

double ReportData::growth_per_level(const std::string& curve) const {
  std::vector<std::pair<double, double>> p;
  for (const BenchRun* r : select("d", "", curve))
    if (r->result.ok() && r->result.cpu_s > 0) p.push_back({r->x, std::log(r->result.cpu_s)});
  return std::exp(slope(p));
}

}  // namespace catoptric::bench
