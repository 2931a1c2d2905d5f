#include "svg/driver_svg.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "common/vector_page.hpp"
#include "common/coons_pieces.hpp"

namespace catoptric::drivers {

namespace {

using forest::Colour;
using forest::Point;

// Fixed two decimals with trailing zeros dropped: "12.5", "3", "-0.25".
void append_number(std::string& s, double v) {
  char buf[320];  // any double: a hostile forest can put a point at 1e300 (309 digits)
  double r = std::round(v * 100) / 100;
  if (r == 0) r = 0;  // no "-0"
  int n = std::snprintf(buf, sizeof buf, "%.2f", r);
  while (n > 0 && buf[n - 1] == '0') --n;
  if (n > 0 && buf[n - 1] == '.') --n;
  s.append(buf, n);
}

void append_point(std::string& s, Point p) {
  append_number(s, p.x);
  s += ',';
  append_number(s, p.y);
}

std::string hex_colour(const Colour& c) {
  auto q = [](double v) { return v > 0 ? (v < 1 ? int(v * 255 + 0.5) : 255) : 0; };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", q(c.r), q(c.g), q(c.b));
  return buf;
}

// A cubic whose control points lie on its chord (within 1/100 device unit, the output's
// precision) is written as a line: trapezoid sides and the pieces of straight Coons patches.
bool is_straight(const VectorPage& page, const forest::Bezier& b) {
  const Point a = page.map(b.p[0]), d = page.map(b.p[3]);
  const double dx = d.x - a.x, dy = d.y - a.y, len = std::hypot(dx, dy);
  for (int k = 1; k <= 2; ++k) {
    const Point c = page.map(b.p[k]);
    const double off = len > 0 ? std::abs((c.x - a.x) * dy - (c.y - a.y) * dx) / len
                               : std::hypot(c.x - a.x, c.y - a.y);
    if (off > 0.01) return false;
    // Control points must also lie between the ends, or the "line" would be traversed twice.
    const double t = len > 0 ? ((c.x - a.x) * dx + (c.y - a.y) * dy) / (len * len) : 0;
    if (t < -1e-9 || t > 1 + 1e-9) return false;
  }
  return true;
}

// Path coordinates in whole hundredths of a device unit. After the absolute moveto, segments
// are relative ("c", "l") to the quantised current point, so the file is shorter and no
// rounding error accumulates along a loop.
struct Fixed {
  long x, y;
};
Fixed fixed(Point p) {
  return {std::lround(p.x * 100), std::lround(p.y * 100)};
}

void append_hundredths(std::string& s, long v) {
  if (v < 0) s += '-', v = -v;
  s += std::to_string(v / 100);
  const long frac = v % 100;
  if (frac == 0) return;
  s += '.';
  s += char('0' + frac / 10);
  if (frac % 10) s += char('0' + frac % 10);
}

void append_delta(std::string& s, Fixed to, Fixed from) {
  append_hundredths(s, to.x - from.x);
  s += ',';
  append_hundredths(s, to.y - from.y);
}

void append_beziers(std::string& d, const VectorPage& page, const forest::Bezier* b, size_t n) {
  if (n == 0) return;
  Fixed at = fixed(page.map(b[0].p[0]));
  d += 'M';
  append_hundredths(d, at.x);
  d += ',';
  append_hundredths(d, at.y);
  char last = 'M';
  for (size_t i = 0; i < n; ++i) {
    const bool line = is_straight(page, b[i]);
    // The closing segment of a loop is implied by Z when it is a line.
    if (line && i + 1 == n && n > 1) break;
    const char cmd = line ? 'l' : 'c';
    if (cmd != last) {
      d += cmd;
    } else {
      d += ' ';
    }
    last = cmd;
    if (!line) {
      append_delta(d, fixed(page.map(b[i].p[1])), at);
      d += ' ';
      append_delta(d, fixed(page.map(b[i].p[2])), at);
      d += ' ';
    }
    const Fixed end = fixed(page.map(b[i].p[3]));
    append_delta(d, end, at);
    at = end;
  }
  d += 'Z';
}

std::string path_data(const VectorPage& page, const std::vector<forest::Loop>& loops) {
  std::string d;
  for (const forest::Loop& loop : loops)
    append_beziers(d, page, loop.segments.data(), loop.segments.size());
  return d;
}

}  // namespace

std::string xml_id(const std::string& name, std::set<std::string>& used) {
  std::string id;
  for (unsigned char c : name)
    id += (std::isalnum(c) || c == '_' || c == '-' || c == '.') ? char(c) : '_';
  if (id.empty() || !(std::isalpha(static_cast<unsigned char>(id[0])) || id[0] == '_'))
    id = "n" + id;
  std::string unique = id;
  for (int k = 2; used.count(unique); ++k) unique = id + "-" + std::to_string(k);
  used.insert(unique);
  return unique;
}

void draw_svg(ForestSource& source, const DriverOptions& options, OutputFile& out) {
  const forest::Forest& f = source.forest();
  const VectorPage page = vector_page(f, options, {96.0, true, "", 96.0});
  std::string s;
  s += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"";
  append_number(s, page.page_w);
  s += "px\" height=\"";
  append_number(s, page.page_h);
  s += "px\" viewBox=\"0 0 ";
  append_number(s, page.page_w);
  s += ' ';
  append_number(s, page.page_h);
  s += "\">\n<title>catoptric</title>\n";
  // The picture rectangle: the clip that keeps the page outside it background only.
  std::string rect = "x=\"";
  append_number(rect, page.pic_x0);
  rect += "\" y=\"";
  append_number(rect, page.pic_y0);
  rect += "\" width=\"";
  append_number(rect, page.pic_x1 - page.pic_x0);
  rect += "\" height=\"";
  append_number(rect, page.pic_y1 - page.pic_y0);
  rect += "\"";
  s += "<defs><clipPath id=\"picture\"><rect " + rect + "/></clipPath></defs>\n";
  // The background fills the whole page, as the raster drivers fill their whole device.
  s += "<rect id=\"background\" width=\"100%\" height=\"100%\" fill=\"" +
       (options.outlines ? std::string("#ffffff") : hex_colour(f.background)) + "\"/>\n";
  if (options.outlines)
    s += "<g clip-path=\"url(#picture)\" fill=\"none\" stroke=\"#000000\" stroke-width=\"0.35\" "
         "stroke-linejoin=\"round\">\n";
  else
    s += "<g clip-path=\"url(#picture)\" fill-rule=\"nonzero\" stroke=\"none\">\n";

  // Patches by level, in the subdivision's order within a level.
  std::map<uint32_t, std::vector<size_t>> by_level;
  for (size_t i = 0; i < f.subdivision.size(); ++i)
    by_level[f.nodes.at(f.subdivision[i].node).level].push_back(i);
  std::set<std::string> used = {"picture", "background"};
  std::vector<FlatPiece> pieces;
  // Phong pieces: within piece_tolerance, or one device unit across (docs/drivers.md).
  const double tolerance = piece_tolerance(f), min_size = 1.0 / page.scale;
  for (const auto& [level, indices] : by_level) {
    s += "<g id=\"" + xml_id("level" + std::to_string(level), used) + "\">\n";
    for (size_t i : indices) {
      const forest::Patch& patch = f.subdivision[i];
      const std::string id = xml_id(f.node_name(patch.node), used);
      const std::string d = path_data(page, patch.boundary);
      if (options.outlines || patch.colour.is_constant()) {
        s += "<path id=\"" + id + "\"";
        if (!options.outlines) s += " fill=\"" + hex_colour(patch.colour.constant) + "\"";
        s += " d=\"" + d + "\"/>\n";
        continue;
      }
      // Phong: the region in its mean colour, then the flat pieces clipped to the region. Each
      // piece is also stroked in its own colour (1 px wide): anti-aliasing renderers leave
      // seams where shapes abut (conflation), and the stroke covers them with a colour
      // within the tolerance of the neighbour's; the clip keeps it inside the patch.
      const std::string clip = xml_id(id + "-clip", used);
      s += "<g id=\"" + id + "\">\n<clipPath id=\"" + clip + "\"><path d=\"" + d +
           "\"/></clipPath>\n<path fill=\"" + hex_colour(mean_colour(patch.colour)) + "\" d=\"" +
           d + "\"/>\n<g clip-path=\"url(#" + clip +
           ")\" stroke-width=\"1\" stroke-linejoin=\"round\">\n";
      for (const forest::CoonsPatch& cp : patch.colour.mesh) {
        pieces.clear();
        coons_flat_pieces(cp, tolerance, pieces, min_size);
        for (const FlatPiece& piece : pieces) {
          const std::string colour = hex_colour(piece.colour);
          s += "<path fill=\"" + colour + "\" stroke=\"" + colour + "\" d=\"";
          append_beziers(s, page, piece.edges, 4);
          s += "\"/>\n";
        }
      }
      s += "</g>\n</g>\n";
      if (s.size() > (1u << 20)) out.write(s.data(), s.size()), s.clear();
    }
    s += "</g>\n";
  }
  s += "</g>\n</svg>\n";
  out.write(s.data(), s.size());
}

}  // namespace catoptric::drivers
