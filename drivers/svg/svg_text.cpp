#include "svg/svg_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/device_path.hpp"
#include "raster/flatten.hpp"

namespace catoptric::drivers {

using forest::Colour;
using forest::Point;

namespace {

constexpr int kMaxSvgSteps = 4096;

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

}  // namespace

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

std::string hex_colour(const Colour& c) {
  auto q = [](double v) { return v > 0 ? (v < 1 ? int(v * 255 + 0.5) : 255) : 0; };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", q(c.r), q(c.g), q(c.b));
  return buf;
}

void append_beziers(std::string& d, const VectorPage& page, const forest::Bezier* b, size_t n,
                    double flatness, double tol) {
  if (n == 0) return;
  const DeviceLoop loop = device_loop(page, b, n, tol);
  Fixed at = fixed(loop.start);
  d += 'M';
  append_hundredths(d, at.x);
  d += ',';
  append_hundredths(d, at.y);
  char last = 'M';
  Point from = loop.start;
  const size_t m = loop.segments.size();
  for (size_t i = 0; i < m; ++i) {
    const DeviceSegment& s = loop.segments[i];
    // The closing segment of a loop is implied by Z when it is a line.
    if (s.line && i + 1 == m && m > 1) break;
    if (!s.line && flatness > 0) {
      const forest::Bezier q{{from, s.c1, s.c2, s.end}};
      // A hostile forest's huge cubic is cut into at most kMaxSvgSteps lines.
      const int steps = std::min(raster::flatten_steps(q, flatness), kMaxSvgSteps);
      // The last point of a loop's last cubic is its start again: Z draws that chord.
      const int emit = i + 1 == m && m > 1 ? steps - 1 : steps;
      for (int k = 1; k <= emit; ++k) {
        const Fixed to =
            k == steps ? fixed(q.p[3]) : fixed(forest::bezier_point(q, double(k) / steps));
        d += last == 'l' ? ' ' : 'l';
        last = 'l';
        append_delta(d, to, at);
        at = to;
      }
      from = s.end;
      continue;
    }
    const char cmd = s.line ? 'l' : 'c';
    d += cmd != last ? cmd : ' ';
    last = cmd;
    if (!s.line) {
      append_delta(d, fixed(s.c1), at);
      d += ' ';
      append_delta(d, fixed(s.c2), at);
      d += ' ';
    }
    const Fixed end = fixed(s.end);
    append_delta(d, end, at);
    at = end;
    from = s.end;
  }
  d += 'Z';
}

std::string path_data(const VectorPage& page, const std::vector<std::vector<forest::Bezier>>& loops,
                      double flatness, double tol) {
  std::string d;
  for (const std::vector<forest::Bezier>& loop : loops)
    append_beziers(d, page, loop.data(), loop.size(), flatness, tol);
  return d;
}

}  // namespace catoptric::drivers
