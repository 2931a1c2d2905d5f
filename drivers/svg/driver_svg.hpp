// SVG (`svg`), written as text: one <path> per subdivision patch with its flat fill (nonzero
// rule), phong colour fields cut into flat-coloured Coons pieces (svg/coons_pieces.hpp, within
// kPieceColourTolerance per channel, plus 8-bit colour rounding), grouped as one <g> per
// reflection level with readable, XML-valid, unique ids per node (Forest::node_name).
// Coordinates are px (96 per inch) in hundredths (error <= 0.005 px), relative after each M.
#pragma once

#include <cstddef>
#include <set>
#include <string>

#include "driver.hpp"

namespace catoptric::drivers {

void draw_svg(ForestSource& source, const DriverOptions& options, OutputFile& out);

// librsvg (rsvg-convert, GNOME's viewers) refuses a file of more than this many XML elements
// ("cannot load more than 1000000 XML elements"); Chromium draws it. A phong protein of 5 684
// atoms at depth 1 (PyMOL's 1tii, its limb estimates each a gradient of two stops and a path)
// writes 1.02 million. The driver warns on stderr when its file has more (docs/drivers.md).
inline constexpr size_t kLibrsvgElementLimit = 1000000;

// The XML elements that start in `text`: each '<' not followed by '/', '!' or '?'.
size_t count_svg_elements(const std::string& text);

// A node name as an XML id (NCName): invalid characters become '_', a name that cannot
// start an NCName gets the prefix "n"; the result is made unique against `used` by
// suffixes "-2", "-3", ... and inserted into it.
std::string xml_id(const std::string& name, std::set<std::string>& used);

}  // namespace catoptric::drivers
