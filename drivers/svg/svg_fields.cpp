#include "svg/svg_fields.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "forest/shading_field.hpp"
#include "raster/coverage_raster.hpp"
#include "svg/driver_svg.hpp"
#include "svg/gradient_tiles.hpp"
#include "svg/svg_text.hpp"

namespace catoptric::drivers {

namespace {

// Tiles overlap their neighbours by this much (device units) on every side: a tile's edge then
// lies over its neighbour's colour, within the tolerance, at any zoom.
constexpr double kOverlap = 0.5;

double clamp01(double v) {
  return v > 0 ? (v < 1 ? v : 1) : 0;
}

void attribute(std::string& s, const char* name, double v) {
  s += ' ';
  s += name;
  s += "=\"";
  append_number(s, v);
  s += '"';
}

// Three decimals, no leading zero: ".125", "-.05", "1".
void unit_attribute(std::string& s, const char* name, double v) {
  char buf[32];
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

}  // namespace

void append_field_shape(std::string& s, const forest::Forest& f, const VectorPage& page,
                        const PaintShape& shape, const std::string& id, std::set<std::string>& used,
                        FieldStats& stats) {
  double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = HUGE_VAL, y1 = -HUGE_VAL;
  for (const auto& loop : shape.loops)
    for (const forest::Bezier& b : loop)
      for (const forest::Point& p : b.p) {
        const forest::Point d = page.map(p);
        x0 = std::min(x0, d.x), x1 = std::max(x1, d.x), y0 = std::min(y0, d.y),
        y1 = std::max(y1, d.y);
      }
  if (!(x1 > x0) || !(y1 > y0)) return;
  // The field at a device point (clamped: the file writes 8-bit colours).
  auto field = [&](double x, double y) {
    const double px = (x - page.origin_x) / page.scale;
    const double py =
        page.y_down ? (page.origin_y - y) / page.scale : (y - page.origin_y) / page.scale;
    const forest::Colour c = forest::shading_field(f, shape.node, px, py);
    return forest::Colour{clamp01(c.r), clamp01(c.g), clamp01(c.b)};
  };
  // The shape's coverage of each device unit (the exact rasteriser), over its box.
  TileMask cover;
  cover.x0 = int(std::floor(x0)) - 1, cover.y0 = int(std::floor(y0)) - 1;
  cover.w = int(std::ceil(x1)) + 1 - cover.x0, cover.h = int(std::ceil(y1)) + 1 - cover.y0;
  {
    raster::BandRaster band(cover.w, cover.h);
    band.begin(0, cover.h);
    std::vector<forest::Loop> loops;
    for (const auto& l : shape.loops) loops.push_back({l, {}});
    band.add_region(loops, {page.scale, page.origin_x - cover.x0, page.origin_y - cover.y0},
                    {1, 1, 1});
    cover.coverage = band.coverage();
  }
  const std::vector<GradientTile> tiles = gradient_tiles(field, cover);
  const std::string mask = xml_id(id + "-mask", used);
  // mask-type alpha: the mask is the shape's coverage itself (a luminance mask would pass the
  // anti-aliased edge through a colour-space conversion and darken it).
  s += "<mask id=\"" + mask + "\" mask-type=\"alpha\" maskUnits=\"userSpaceOnUse\"";
  attribute(s, "x", std::floor(x0) - 2), attribute(s, "y", std::floor(y0) - 2);
  attribute(s, "width", std::ceil(x1) - std::floor(x0) + 4),
      attribute(s, "height", std::ceil(y1) - std::floor(y0) + 4);
  s += "><path fill=\"#ffffff\" d=\"" + path_data(page, shape.loops) + "\"/></mask>\n";
  s += "<g id=\"" + id + "\" mask=\"url(#" + mask + ")\">\n";
  for (const GradientTile& t : tiles) {
    const std::string g = xml_id("g" + base36(stats.tiles++), used);
    // Gradient vector in the units of the tile's (square) box: the gradient's default units,
    // which keep directions as the box is square.
    const double bx = t.x0 - kOverlap, by = t.y0 - kOverlap, side = t.x1 - t.x0 + 2 * kOverlap;
    s += "<linearGradient id=\"" + g + "\"";
    unit_attribute(s, "x1", (t.from.x - bx) / side),
        unit_attribute(s, "y1", (t.from.y - by) / side);
    unit_attribute(s, "x2", (t.to.x - bx) / side), unit_attribute(s, "y2", (t.to.y - by) / side);
    s += '>';
    for (const GradientStop& stop : t.stops) {
      s += "<stop";
      if (stop.offset > 0) unit_attribute(s, "offset", stop.offset);  // 0 is the default
      s += " stop-color=\"" + hex_colour(stop.colour) + "\"/>";
    }
    s += "</linearGradient><rect";
    attribute(s, "x", bx), attribute(s, "y", by), attribute(s, "width", side),
        attribute(s, "height", side);
    s += " fill=\"url(#" + g + ")\"/>\n";
    stats.stops += t.stops.size();
  }
  s += "</g>\n";
}

}  // namespace catoptric::drivers
