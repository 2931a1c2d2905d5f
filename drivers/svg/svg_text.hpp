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
// A closed loop of cubics as path data ("M... c... l... Z"), straight cubics and runs of them
// as lines within `tol` device units (common/device_path.hpp). With `flatness` > 0 every curved
// cubic is written as lines within `flatness` device units of it (plus the hundredth the points
// are rounded to; the steps are raster::flatten_steps's, at most 4096 per cubic); 0 keeps the
// cubics.
constexpr double kSvgPathFloor = 0.01;  // the hundredth of a device unit the points are written to
void append_beziers(std::string& d, const VectorPage& page, const forest::Bezier* b, size_t n,
                    double flatness = 0, double tol = kSvgPathFloor);
std::string path_data(const VectorPage& page, const std::vector<std::vector<forest::Bezier>>& loops,
                      double flatness = 0, double tol = kSvgPathFloor);

}  // namespace catoptric::drivers
