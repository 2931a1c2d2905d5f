#include "hpgl/driver_hpgl.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "hpgl/hatch.hpp"
#include "hpgl/plot_strokes.hpp"
#include "hpgl/stroke_order.hpp"
#include "common/vector_page.hpp"
#include "common/coons_pieces.hpp"
#include "common/device_path.hpp"
#include "core/error.hpp"

namespace catoptric::drivers {

namespace {

using forest::Bezier;
using forest::Point;

constexpr double kUnitsPerInch = 1016;  // 40 plotter units per mm
constexpr int kPenCount = 8;

struct IPoint {
  long x, y;
  bool operator==(const IPoint& o) const { return x == o.x && y == o.y; }
};
IPoint round_point(Point p) {
  return {std::lround(p.x), std::lround(p.y)};
}

void append_pair(std::string& s, IPoint p) {
  s += std::to_string(p.x);
  s += ',';
  s += std::to_string(p.y);
}

// HP-GL/1: PU to the start, then PD coordinate lists (at most 32 pairs per command).
void emit_polyline(std::string& s, const Stroke& st, IPoint& at, bool& pen_down) {
  const IPoint start = round_point(st.points.front());
  if (!(pen_down && start == at)) {
    s += "PU";
    append_pair(s, start);
    s += ";\n";
  }
  at = start;
  int in_command = 0;
  for (size_t i = 1; i < st.points.size(); ++i) {
    const IPoint p = round_point(st.points[i]);
    if (p == at) continue;
    s += in_command == 0 ? "PD" : ",";
    append_pair(s, p);
    at = p;
    if (++in_command == 32) s += ";\n", in_command = 0;
  }
  if (in_command) s += ";\n";
  pen_down = true;
}

// HP-GL/2: straight cubics and hatch segments as PE relative runs, curved cubics as BZ.
void emit_hpgl2(std::string& s, const Stroke& st, IPoint& at, bool& pen_down, double flatness) {
  const IPoint start = round_point(st.points.front());
  std::string pe;  // the open PE run
  auto pe_to = [&](IPoint p) {
    if (p == at) return;
    if (pe.empty()) pe = "PE7";
    append_pe_number(pe, p.x - at.x);
    append_pe_number(pe, p.y - at.y);
    at = p;
  };
  auto flush_pe = [&]() {
    if (!pe.empty()) s += pe + ";\n", pe.clear();
  };
  if (!(pen_down && start == at)) {
    pe = "PE7<=";  // pen up, absolute: no drift from earlier rounding
    append_pe_number(pe, start.x);
    append_pe_number(pe, start.y);
    at = start;
  }
  pen_down = true;
  if (st.curves.empty()) {
    for (size_t i = 1; i < st.points.size(); ++i) pe_to(round_point(st.points[i]));
    flush_pe();
    return;
  }
  bool in_bz = false;
  for (const Bezier& b : st.curves) {
    if (is_straight(b.p, flatness)) {
      if (in_bz) s += ";\n", in_bz = false;
      pe_to(round_point(b.p[3]));
      continue;
    }
    flush_pe();
    s += in_bz ? "," : "PD;BZ";
    for (int k = 1; k <= 3; ++k) {
      append_pair(s, round_point(b.p[k]));
      if (k < 3) s += ',';
    }
    at = round_point(b.p[3]);
    in_bz = true;
  }
  if (in_bz) s += ";\n";
  flush_pe();
}

}  // namespace

void append_pe_number(std::string& s, long value) {
  unsigned long v = (std::labs(value) << 1) | (value < 0 ? 1u : 0u);
  while (v >= 32) {
    s += char(63 + (v & 31));
    v >>= 5;
  }
  s += char(95 + v);
}

std::string hpgl_text(const forest::Forest& f, const DriverOptions& options_in, HpglPlan* plan) {
  // A plotter draws on a physical page: --page or A4 landscape, never a pixel size.
  if (options_in.width_px > 0 || options_in.height_px > 0)
    throw InputError("--size: the hpgl driver plots on a page; give --page (default A4 landscape)");
  DriverOptions options = options_in;
  options.dpi = 0;  // plotter units are the resolution
  const VectorPage page = vector_page(f, options, {kUnitsPerInch, false, "297x210mm", 96});
  StrokeOptions so;
  so.flatness = 0.5;        // 0.0125 mm
  so.merge_distance = 1.0;  // 0.025 mm, one plotter step
  so.keep_curves = options.hpgl2;
  so.pens = kPenCount;
  std::vector<Stroke> strokes = boundary_strokes(f, page, so);
  const size_t boundary_count = strokes.size();
  if (options.hatch && !options.outlines) {
    std::vector<HatchLine> lines;
    for (const forest::Patch& patch : f.subdivision) {
      lines.clear();
      const double spacing = hatch_spacing(mean_colour(patch.colour), 0.4 * kUnitsPerInch / 25.4);
      hatch_patch(patch, page, spacing, so.flatness, lines);
      // A limb estimate hatches with its mirror's pen (forest-format.md).
      const int pen = 1 + int(f.nodes.at(f.cell_owner(patch.node)).level % kPenCount);
      for (const HatchLine& l : lines) strokes.push_back({pen, {l.a, l.b}, {}});
    }
  }
  const Point home{0, 0};
  HpglPlan stats;
  stats.strokes = boundary_count;
  stats.hatch_lines = strokes.size() - boundary_count;
  stats.travel_before = pen_up_travel(strokes, home);
  order_strokes(strokes, home);
  stats.travel_after = pen_up_travel(strokes, home);
  if (plan) *plan = stats;

  const long W = std::lround(page.page_w), H = std::lround(page.page_h);
  std::string s = "IN;\n";
  s += "IP0,0," + std::to_string(W) + "," + std::to_string(H) + ";\n";
  s += "SC0," + std::to_string(W) + ",0," + std::to_string(H) + ";\n";
  int pen = 0;
  IPoint at{0, 0};
  bool pen_down = false;
  for (const Stroke& st : strokes) {
    if (st.pen != pen) {
      s += "PU;SP" + std::to_string(st.pen) + ";\n";
      pen = st.pen;
      pen_down = false;
    }
    if (options.hpgl2)
      emit_hpgl2(s, st, at, pen_down, so.flatness);
    else
      emit_polyline(s, st, at, pen_down);
  }
  s += "PU;SP0;\n";
  return s;
}

void draw_hpgl(ForestSource& source, const DriverOptions& options, OutputFile& out) {
  HpglPlan plan;
  const std::string text = hpgl_text(source.forest_compact(), options, &plan);
  if (options.progress)
    std::fprintf(stderr, "hpgl: %zu strokes, %zu hatch lines, pen-up travel %.0f -> %.0f units\n",
                 plan.strokes, plan.hatch_lines, plan.travel_before, plan.travel_after);
  out.write(text.data(), text.size());
}

}  // namespace catoptric::drivers
