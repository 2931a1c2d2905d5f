// HP-GL plotter previews (`hpgl`, extensions hpgl plt hgl): the visible boundaries of the
// planar subdivision, each edge once, one pen per reflection level (SP 1 + level % 8), strokes
// ordered to cut pen-up travel. Plotter units (1 = 0.025 mm) on the --page (default A4
// landscape, 11880 x 8400 units), set up with IN; IP 0,0,W,H; SC 0,W,0,H so user units are
// plotter units. HP-GL/1 PU/PD polylines by default; options.hpgl2 writes HP-GL/2 with BZ for
// curved cubics and PE (7-bit, integer coordinates; no fractional-bits flag) for straight runs.
// options.hatch adds hatch lines clipped to each patch (denser for darker patches).
#pragma once

#include <string>

#include "driver.hpp"

namespace catoptric::drivers {

void draw_hpgl(ForestSource& source, const DriverOptions& options, OutputFile& out);

// Statistics of the last plan, for docs and benchmarks.
struct HpglPlan {
  size_t strokes = 0, hatch_lines = 0;
  double travel_before = 0, travel_after = 0;  // pen-up travel, plotter units
};
// The HP-GL text for a forest and the plan's statistics (draw_hpgl writes this text).
std::string hpgl_text(const forest::Forest& forest, const DriverOptions& options, HpglPlan* plan);

// HP-GL/2 PE number encoding, 7-bit (base 32): sign in the low bit, least significant digit
// first, digits 63..94, the last digit 95..126.
void append_pe_number(std::string& s, long value);

}  // namespace catoptric::drivers
