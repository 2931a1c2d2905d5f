// Section 2 of the report: speed against accuracy, one table and two charts per scene, and the
// cheapest setting of each curve that meets the bar.
#include <algorithm>

#include "methods/method.hpp"
#include "report/report_data.hpp"
#include "report/svg_chart.hpp"

namespace catoptric::bench {
namespace {

void scene_table(const ReportData& d, const std::string& sc, const std::vector<std::string>& cs,
                 std::ostringstream& md) {
  const BenchRun* first = d.select("accuracy", sc).front();
  md << "### " << sc << " (" << first->width << " x " << first->height << ", d = " << first->depth
     << ")\n\n![mean error, " << sc << "](accuracy-" << sc << "-mean.svg) ![pixels over 4/255, "
     << sc << "](accuracy-" << sc
     << "-over4.svg)\n\n| curve | knob | CPU s | peak MB | mean /255 | over 4/255 | bar |\n"
     << "|---|---|---|---|---|---|---|\n";
  for (const std::string& c : cs)
    for (const BenchRun* r : d.select("accuracy", sc, c)) {
      md << "| " << c << " | " << r->knob << " | ";
      if (!r->result.ok()) {
        md << "**" << r->result.status() << "** | | | | |\n";
        continue;
      }
      md << secs(r->result.cpu_s) << " | " << mb(r->result.max_rss_kb) << " | ";
      if (r->has_diff)
        md << f("%.3f", r->diff.mean_abs * 255) << " | "
           << f("%.2f%%", 100 * (1 - r->diff.within_4)) << " | "
           << (r->diff.meets_bar() ? "met" : "missed") << " |\n";
      else
        md << " | | " << r->note << " |\n";
    }
  md << "\n";
}

void scene_charts(const ReportData& d, const std::string& sc, const std::vector<std::string>& cs) {
  for (int over = 0; over < 2; ++over) {
    Chart ch;
    ch.title = std::string(over ? "Pixels over 4/255" : "Mean error") + " against time: " + sc;
    ch.x_label = "CPU time (s)";
    ch.y_label = over ? "pixels more than 4/255 off (%)" : "mean abs difference (/255)";
    ch.log_x = true;
    ch.log_y = true;
    ch.lines.push_back(over ? ChartLine{1.0, "bar: 1%"} : ChartLine{1.0, "bar: 1/255"});
    for (const std::string& c : cs) {
      ChartSeries s;
      s.name = c;
      s.colour = d.colour_of(c);
      s.dashed = d.is_variant_curve(c);
      for (const BenchRun* r : d.select("accuracy", sc, c))
        if (r->result.ok() && r->has_diff) {
          s.x.push_back(std::max(r->result.cpu_s, 1e-3));
          // Log axis: an exact zero is drawn at the floor.
          s.y.push_back(
              std::max(over ? 100 * (1 - r->diff.within_4) : 255 * r->diff.mean_abs, 1e-3));
          std::string lab = r->knob;
          for (const char* p : {"spp ", "tol ", " px"}) {
            const size_t at = lab.find(p);
            if (at != std::string::npos) lab.erase(at, std::string(p).size());
          }
          s.labels.push_back(lab);
        }
      ch.series.push_back(s);
    }
    write_report_file(d.config.out_dir + "/accuracy-" + sc + (over ? "-over4" : "-mean") + ".svg",
                      svg_chart(ch));
  }
}

void cheapest_table(const ReportData& d, const std::vector<std::string>& scenes,
                    std::ostringstream& md) {
  md << "Cheapest setting meeting the bar (CPU s, knob):\n\n| scene |";
  const std::vector<std::string> all = d.curves("accuracy");
  for (const std::string& c : all) md << " " << c << " |";
  md << "\n|---|";
  for (size_t k = 0; k < all.size(); ++k) md << "---|";
  md << "\n";
  for (const std::string& sc : scenes) {
    md << "| " << sc << " |";
    for (const std::string& c : all) {
      const BenchRun* b = d.cheapest_meeting_bar(sc, c);
      md << " " << (b ? secs(b->result.cpu_s) + " (" + b->knob + ")" : std::string("none")) << " |";
    }
    md << "\n";
  }
  md << "\n";
}

// "`rt` and `mzm`" for the registered methods with `knob`.
std::string methods_with(const ReportData& d, MethodKnob knob) {
  std::vector<std::string> names;
  for (const RenderMethod& m : render_methods())
    if (m.knob == knob && d.registered(m.name)) names.push_back("`" + m.name + "`");
  std::string out;
  for (size_t k = 0; k < names.size(); ++k)
    out += (k == 0 ? "" : k + 1 == names.size() ? " and " : ", ") + names[k];
  return out.empty() ? "none" : out;
}

// "mpa's --order thesis, mzm's --z thesis" for the non-default variants of every option.
std::string variant_list(const ReportData& d) {
  std::string out;
  for (const RenderMethod& m : render_methods())
    if (d.registered(m.name))
      for (const MethodOption& o : m.options)
        for (size_t k = 1; k < o.variants.size(); ++k)
          out += (out.empty() ? "" : ", ") + m.name + "'s --" + o.name + " " + o.variants[k];
  return out.empty() ? "none" : out;
}

}  // namespace

void write_accuracy(const ReportData& d, std::ostringstream& md) {
  md << "## 2. Speed against accuracy\n\nEach method is a curve over its own knob: "
     << methods_with(d, MethodKnob::kSpp) << " over --spp (N x N samples per pixel), "
     << methods_with(d, MethodKnob::kTol)
     << " over --tol (in pixels of the output; the CLI takes it as a fraction of the image "
        "height), POV-Ray over its anti-aliasing (none; +AM1 +A0 +Rn: every pixel gets its "
        "centre ray plus an n x n grid, no jitter; +AM2 +A0 +R3: corner subdivision). The "
        "methods' other variants are dashed curves of their own: "
     << variant_list(d) << ". x = CPU time (log), y = error against rt --spp 16.\n\n";
  const std::vector<std::string> scenes = d.scenes("accuracy");
  for (const std::string& sc : scenes) {
    std::vector<std::string> cs;
    for (const BenchRun* r : d.select("accuracy", sc))
      if (std::find(cs.begin(), cs.end(), r->curve) == cs.end()) cs.push_back(r->curve);
    scene_table(d, sc, cs, md);
    scene_charts(d, sc, cs);
  }
  cheapest_table(d, scenes, md);
}

}  // namespace catoptric::bench
