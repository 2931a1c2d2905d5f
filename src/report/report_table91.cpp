// Section 1 of the report: Table 9.1 of the thesis, measured: time and peak memory against n,
// d and R, as tables and charts.
#include <cmath>

#include "methods/method.hpp"
#include "report/report_data.hpp"
#include "report/svg_chart.hpp"

namespace catoptric::bench {
namespace {

void sweep_charts(const ReportData& d, const std::string& sec, const std::string& xname,
                  const std::string& what, bool log_x) {
  for (int mem = 0; mem < 2; ++mem) {
    Chart ch;
    ch.title = (mem ? "Peak memory against " : "CPU time against ") + xname + " (" + what + ")";
    ch.x_label = xname;
    ch.y_label = mem ? "peak resident memory (MB)" : "CPU time (s)";
    ch.log_x = log_x;
    ch.log_y = true;
    for (const std::string& c : d.curves(sec)) {
      ChartSeries s;
      s.name = c;
      s.colour = d.colour_of(c);
      for (const BenchRun* r : d.select(sec, "", c))
        if (r->result.ok()) {
          s.x.push_back(r->x);
          s.y.push_back(mem ? r->result.max_rss_kb / 1024.0 : r->result.cpu_s);
        }
      ch.series.push_back(s);
    }
    write_report_file(d.config.out_dir + "/" + (mem ? "memory-" : "time-") + sec + ".svg",
                      svg_chart(ch));
  }
}

void sweep(const ReportData& d, std::ostringstream& md, const std::string& sec,
           const std::string& xname, const std::string& what, bool log_x) {
  if (!d.has(sec)) return;
  const std::vector<std::string> cs = d.curves(sec);
  const BenchRun* any = d.select(sec).front();
  md << "### Against " << xname << ": " << what;
  if (sec != "R") md << ", " << any->width << " x " << any->height;
  md << "\n\n![time against " << sec << "](time-" << sec << ".svg) ![memory against " << sec
     << "](memory-" << sec << ".svg)\n\n| " << sec << " |";
  for (const std::string& c : cs) md << " " << c << " |";
  md << "\n|---|";
  for (size_t k = 0; k < cs.size(); ++k) md << "---|";
  md << "\n";
  for (double v : d.xs(sec)) {
    md << "| " << v << " |";
    for (const std::string& c : cs) {
      const BenchRun* r = d.point(sec, c, v);
      if (!r)
        md << " |";
      else if (r->result.ok())
        md << " " << secs(r->result.cpu_s) << " s / " << mb(r->result.max_rss_kb) << " MB |";
      else
        md << " **" << r->result.status() << "** |";
    }
    md << "\n";
  }
  md << "\n";
  sweep_charts(d, sec, xname, what, log_x);
}

// Every sample at 512 px: each method's CPU time, and the CTM's over rt's at 4 x 4 samples.
void samples_table(const ReportData& d, std::ostringstream& md) {
  if (!d.has("samples")) return;
  const std::vector<std::string> cs = d.curves("samples");
  const std::string rt4 = reference_method().name + " spp 4";
  md << "### The samples, each method at its default\n\n"
        "Each sample at its own depth and aspect, 512 px on the larger side (160 with --quick). The last column is the CTM's CPU time over rt's at 4 x 4 "
        "samples per pixel, from the same run (issue 11 asks it under 1 on every sample).\n\n| "
        "sample | size |";
  for (const std::string& c : cs) md << " " << c << " |";
  md << " ctm / " << rt4 << " |\n|---|---|";
  for (size_t k = 0; k <= cs.size(); ++k) md << "---|";
  md << "\n";
  for (const std::string& sc : d.scenes("samples")) {
    const std::vector<const BenchRun*> runs = d.select("samples", sc);
    md << "| " << sc << " | " << runs.front()->width << " x " << runs.front()->height << " |";
    double ctm = NAN, rt = NAN;
    for (const std::string& c : cs) {
      const std::vector<const BenchRun*> r = d.select("samples", sc, c);
      if (r.empty()) {
        md << " |";
      } else if (r[0]->result.ok()) {
        md << " " << secs(r[0]->result.cpu_s) << " s |";
        if (c == "ctm") ctm = r[0]->result.cpu_s;
        if (c == rt4) rt = r[0]->result.cpu_s;
      } else {
        md << " **" << r[0]->result.status() << "** |";
      }
    }
    md << " " << (std::isfinite(ctm) && rt > 0 ? f("%.2f", ctm / rt) : std::string("n/a")) << " |\n";
  }
  md << "\n";
}

}  // namespace

void write_table91(const ReportData& d, std::ostringstream& md) {
  md << "## 1. Table 9.1, measured\n\nThe thesis's claims (Table 9.1, chapter 9):\n\n"
     << "| method | | time | space | registered |\n|---|---|---|---|---|\n";
  for (const RenderMethod& m : render_methods())
    if (!m.thesis.method.empty())
      md << "| `" << m.name << "` | " << m.thesis.method << " | " << m.thesis.time << " | "
         << m.thesis.space << " | " << (d.registered(m.name) ? "yes" : "*not yet: placeholder*")
         << " |\n";
  md << "| POV-Ray 3.7 | outside ray tracer, for comparison | | | "
     << (d.in.pov_version.empty() ? "not run" : "yes") << " |\n\n"
     << "Each method runs at its default setting (rt and mzm one sample per pixel, ctm/mpa/spa a "
        "quarter-pixel tolerance, POV-Ray without anti-aliasing), writing the picture to "
        "/dev/null. Cells: CPU seconds / peak MB.\n\n";
  sweep(d, md, "n", "n (spheres)",
        "random scenes (src/scene/random_scene.hpp, random seed 1000 + n), d = 2", true);
  sweep(d, md, "d", "d (levels)", "five-balls", false);
  sweep(d, md, "R", "R (pixels per side)", "five-balls, d = 4", true);
  samples_table(d, md);
}

}  // namespace catoptric::bench
