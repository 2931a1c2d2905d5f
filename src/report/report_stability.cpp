// Section 3 of the report (stability), the notes on POV-Ray and the files, and results.csv.
#include <map>

#include "report/report_data.hpp"

namespace catoptric::bench {

void write_stability(const ReportData& d, std::ostringstream& md) {
  md << "## 3. Stability: whole scenes of the weak configurations\n\nThe configurations of "
        "docs/stability.md (which checks the contour primitives alone) as whole scenes, each "
        "method at an anti-aliased setting (rt and mzm --spp 8, ctm/mpa/spa the default "
        "quarter-pixel tolerance, POV-Ray +AM2 +A0 +R3), against rt --spp 16. **accurate** = "
        "meets the bar; "
        "**wrong** = mean above 4/255 or more than 10% of pixels over 4/255; **degraded** = in "
        "between; **failed** / **timeout** = no picture (exit code, signal, or the time "
        "limit). Cells: verdict, mean /255, pixels over 4/255.\n\n| case | scene |";
  const std::vector<std::string> cs = d.curves("stability");
  for (const std::string& c : cs) md << " " << c << " |";
  md << "\n|---|---|";
  for (size_t k = 0; k < cs.size(); ++k) md << "---|";
  md << "\n";
  const std::vector<std::string> cases = d.scenes("stability");
  std::map<std::string, std::map<std::string, int>> tally;
  for (const std::string& k : cases) {
    auto it = d.in.stability_what.find(k);
    md << "| " << k << " | " << (it != d.in.stability_what.end() ? it->second : "") << " |";
    for (const std::string& c : cs) {
      const auto v = d.select("stability", k, c);
      if (v.empty()) {
        md << " |";
        continue;
      }
      const BenchRun& r = *v.front();
      const std::string verdict = stability_verdict(r);
      tally[c][verdict.substr(0, verdict.find(' '))]++;
      md << " " << (verdict == "accurate" ? verdict : "**" + verdict + "**");
      if (r.has_diff)
        md << " " << f("%.2f", 255 * r.diff.mean_abs) << ", "
           << f("%.1f%%", 100 * (1 - r.diff.within_4));
      md << " |";
    }
    md << "\n";
  }
  md << "| **total** | |";
  for (const std::string& c : cs) {
    md << " ";
    bool first = true;
    for (auto& [v, n] : tally[c]) {
      md << (first ? "" : ", ") << n << " " << v;
      first = false;
    }
    md << " |";
  }
  md << "\n\n";
}

void write_pov_notes(const ReportData& d, std::ostringstream& md) {
  md << "## 4. POV-Ray: the converter\n\n"
        "`catoptric export-pov SCENE -o F.pov` (src/scene/pov_export.cpp) writes the spec's "
        "model for POV-Ray 3.7 (Debian 12 `povray`, installed by scripts/setup-bench.sh):\n\n"
        "- **camera**: explicit `location`, `direction` = f, `right` = 2w r, `up` = 2h u (no "
        "`look_at`, no `angle`): POV-Ray's ray through pixel (i, j) is direction + x0 right + y0 "
        "up with x0 = (i + 0.5)/W - 0.5 and y0 = 0.5 - (j + 0.5)/H, which is the spec's pixel "
        "centre; `orthographic` likewise moves the origin by x0 right + y0 up;\n"
        "- **flat shading**: `finish { ambient 1 diffuse 0 phong 0 specular 0 reflection { K } "
        "}` "
        "with `ambient_light 1`: colour = C + K x (reflected ray), the background for escaping "
        "rays; `max_trace_level d + 1` (POV-Ray counts the eye ray as level 1; past the limit a "
        "ray returns black, so the last level shows C alone as the spec says); `adc_bailout 0` "
        "(no early cut-off of weak rays);\n"
        "- **phong**: `ambient` = the scene's, `diffuse`, `phong` = specular, `phong_size` = "
        "shininess, `parallel` lights along each light direction and `no_shadow` spheres (a "
        "`shadowless` light would also drop its highlights, measured: up to 137/255 off on "
        "phong-pair): POV-Ray's Phong highlight is (r . l)^size with r the mirrored eye ray, "
        "as the spec's;\n"
        "- **output**: `assumed_gamma 1.0`, `File_Gamma=1.0`, 16-bit PNG (+FN16), no alpha "
        "(-UA), `Dither=off`, no jitter (-J).\n\n"
        "tests/pov/pov_export_test.cpp renders the four samples through POV-Ray (when "
        "installed): one ray per pixel must give rt --spp 1's picture within 2/255, and +AM2 "
        "+R3 must meet the mean bar against rt --spp 16. Measured here, POV-Ray -A against rt "
        "--spp 1 at the accuracy size:\n\n";
  if (d.in.pov_point.empty()) md << "(POV-Ray not run.)\n";
  for (const auto& [scene, diff] : d.in.pov_point)
    md << "- " << scene << ": mean " << f("%.4f", 255 * diff.mean_abs) << "/255, max "
       << f("%.2f", 255 * diff.max_abs) << "/255, " << f("%.3f%%", 100 * diff.within_4)
       << " of pixels within 4/255\n";
  md << "\nThe anti-aliased settings differ from rt's box filter by POV-Ray's own sample "
        "patterns (+AM1 averages the centre ray with the n x n grid), which the accuracy "
        "tables measure. Tiny scenes (the stability suite's scale 1e-6) are below POV-Ray's "
        "fixed intersection tolerances; the converter writes the scene's own coordinates "
        "rather than rescaling them, so the table shows POV-Ray as it is.\n\n";
}

void write_file_notes(std::ostringstream& md) {
  md << "## Files\n\n- `results.csv`: every run (section, scene, curve, knob, size, d, status, "
        "CPU s, wall s, peak KB, mean /255, share within 4/255).\n"
        "- `time-*.svg`, `memory-*.svg`: section 1; `accuracy-*-mean.svg`, "
        "`accuracy-*-over4.svg`: section 2.\n";
}

std::string results_csv(const ReportData& d) {
  std::ostringstream o;
  o << "section,scene,curve,method,knob,x,width,height,depth,status,cpu_s,wall_s,max_rss_kb,"
       "mean_abs_255,within_4\n";
  for (const BenchRun& r : d.in.runs) {
    o << r.section << ",\"" << r.scene << "\",\"" << r.curve << "\"," << r.method << ",\"" << r.knob
      << "\"," << r.x << "," << r.width << "," << r.height << "," << r.depth << ",\""
      << r.result.status() << "\"," << f("%.4f", r.result.cpu_s) << ","
      << f("%.4f", r.result.wall_s) << "," << r.result.max_rss_kb << ",";
    if (r.has_diff)
      o << f("%.5f", 255 * r.diff.mean_abs) << "," << f("%.6f", r.diff.within_4);
    else
      o << ",";
    o << "\n";
  }
  return o.str();
}

}  // namespace catoptric::bench
