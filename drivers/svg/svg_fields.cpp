#include "svg/svg_fields.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "svg/driver_svg.hpp"
#include "common/field_tiles.hpp"
#include "svg/svg_text.hpp"

namespace catoptric::drivers {

namespace {

// Tiles overlap their neighbours by this much (device units) on every side: a tile's edge then
// lies over its neighbour's colour, within the tolerance, at any zoom.
constexpr double kOverlap = 0.5;

void attribute(std::string& s, const char* name, double v) {
  s += ' ';
  s += name;
  s += "=\"";
  append_number(s, v);
  s += '"';
}

// Three decimals, no leading zero: ".125", "-.05", "1".
void unit_attribute(std::string& s, const char* name, double v) {
  char buf[320];  // any double (309 digits at most)
  double r = std::round(v * 1000) / 1000;
  if (r == 0) r = 0;
  int n = std::snprintf(buf, sizeof buf, "%.3f", r);
  while (n > 0 && buf[n - 1] == '0') --n;
  if (n > 0 && buf[n - 1] == '.') --n;
  std::string num(buf, size_t(n));
  if (num.rfind("0.", 0) == 0) num.erase(0, 1);
  if (num.rfind("-0.", 0) == 0) num.erase(1, 1);
  s += ' ';
  s += name;
  s += "=\"" + num + '"';
}

std::string base36(size_t k) {
  std::string out;
  do out.insert(out.begin(), "0123456789abcdefghijklmnopqrstuvwxyz"[k % 36]), k /= 36;
  while (k);
  return out;
}

// `<linearGradient id=...>` for `tile`; returns its id. By default in the units of the tile's
// box grown by kOverlap (the gradient's default units, which keep directions as the box is
// square); `user_space`: in device units, for a path filled with it directly.
std::string append_gradient(std::string& s, const GradientTile& t, bool user_space,
                            std::set<std::string>& used, FieldStats& stats) {
  const std::string g = xml_id("g" + base36(stats.tiles++), used);
  s += "<linearGradient id=\"" + g + "\"";
  if (user_space) {
    s += " gradientUnits=\"userSpaceOnUse\"";
    attribute(s, "x1", t.from.x), attribute(s, "y1", t.from.y);
    attribute(s, "x2", t.to.x), attribute(s, "y2", t.to.y);
  } else {
    const double bx = t.x0 - kOverlap, by = t.y0 - kOverlap, side = t.x1 - t.x0 + 2 * kOverlap;
    unit_attribute(s, "x1", (t.from.x - bx) / side), unit_attribute(s, "y1", (t.from.y - by) / side);
    unit_attribute(s, "x2", (t.to.x - bx) / side), unit_attribute(s, "y2", (t.to.y - by) / side);
  }
  s += '>';
  for (const GradientStop& stop : t.stops) {
    s += "<stop";
    if (stop.offset > 0) unit_attribute(s, "offset", stop.offset);  // 0 is the default
    s += " stop-color=\"" + hex_colour(stop.colour) + "\"/>";
  }
  s += "</linearGradient>";
  stats.stops += t.stops.size();
  return g;
}

}  // namespace

void append_field_shape(std::string& s, const VectorPage& page, const PaintShape& shape,
                        const std::vector<GradientTile>& tiles, const std::string& id,
                        double flatness, double tol, std::set<std::string>& used, FieldStats& stats,
                        const std::vector<GroupedEstimate>& estimates) {
  if (tiles.empty()) return;
  double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = HUGE_VAL, y1 = -HUGE_VAL;
  for (const GradientTile& t : tiles)
    x0 = std::min(x0, t.x0), x1 = std::max(x1, t.x1), y0 = std::min(y0, t.y0), y1 = std::max(y1, t.y1);
  const std::string mask = xml_id(id + "-mask", used);
  // mask-type alpha: the mask is the shape's coverage itself (a luminance mask would pass the
  // anti-aliased edge through a colour-space conversion and darken it).
  s += "<mask id=\"" + mask + "\" mask-type=\"alpha\" maskUnits=\"userSpaceOnUse\"";
  attribute(s, "x", std::floor(x0) - 2), attribute(s, "y", std::floor(y0) - 2);
  attribute(s, "width", std::ceil(x1) - std::floor(x0) + 4),
      attribute(s, "height", std::ceil(y1) - std::floor(y0) + 4);
  s += "><path fill=\"#ffffff\" d=\"" + path_data(page, shape.loops, flatness, tol) + "\"/></mask>\n";
  s += "<g id=\"" + id + "\" mask=\"url(#" + mask + ")\">\n";
  for (const GradientTile& t : tiles) {
    const std::string g = append_gradient(s, t, false, used, stats);
    const double bx = t.x0 - kOverlap, by = t.y0 - kOverlap, side = t.x1 - t.x0 + 2 * kOverlap;
    s += "<rect";
    attribute(s, "x", bx), attribute(s, "y", by), attribute(s, "width", side),
        attribute(s, "height", side);
    s += " fill=\"url(#" + g + ")\"/>\n";
  }
  // The estimates inside the group, over the mirror's field: the mirror's outline, which cuts
  // them, is then anti-aliased once, by the mask, over what the group shows there.
  for (const GroupedEstimate& e : estimates) {
    if (!e.tile) continue;
    const std::string g = append_gradient(s, *e.tile, true, used, stats);
    s += "<path id=\"" + e.id + "\" fill=\"url(#" + g + ")\" d=\"" +
         path_data(page, *e.loops, flatness, tol) + "\"/>\n";
  }
  s += "</g>\n";
}

void append_blended_estimate(std::string& s, const VectorPage& page, const PaintShape& shape,
                             const std::vector<GradientTile>& tiles, const std::string& id,
                             double flatness, double tol, std::set<std::string>& used,
                             FieldStats& stats) {
  if (tiles.empty()) return;  // a shape that encloses nothing
  // One tile (shape_field_tile) covers the whole piece: the path filled with its gradient.
  const std::string g = append_gradient(s, tiles.front(), true, used, stats);
  s += "<path id=\"" + id + "\" fill=\"url(#" + g + ")\" d=\"" + path_data(page, shape.loops, flatness, tol) +
       "\"/>\n";
}

}  // namespace catoptric::drivers
