// The SVG driver's text: numbers in hundredths of a device unit, colours as 8-bit hex, path
// data with relative segments after each M (exact, no drift).
#pragma once

#include <string>
#include <vector>

#include "common/vector_page.hpp"
#include "forest/forest.hpp"

namespace catoptric::drivers {

// Fixed two decimals with trailing zeros dropped: "12.5", "3", "-0.25".
void append_number(std::string& s, double v);
// "#rrggbb", each channel clamped to [0, 1] and rounded (error <= 0.5/255).
std::string hex_colour(const forest::Colour& c);
// A closed loop of cubics as path data ("M... c... l... Z"); straight cubics as lines.
void append_beziers(std::string& d, const VectorPage& page, const forest::Bezier* b, size_t n);
std::string path_data(const VectorPage& page,
                      const std::vector<std::vector<forest::Bezier>>& loops);

}  // namespace catoptric::drivers
