#include "report/svg_chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace catoptric::bench {
namespace {

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '&':
        o += "&amp;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

std::string tick_text(double v) {
  char buf[32];
  const double a = std::fabs(v);
  if (v == 0) return "0";
  if (a >= 1e5 || a < 1e-3)
    std::snprintf(buf, sizeof buf, "%.0e", v);
  else
    std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

struct Axis {
  bool log = false;
  double lo = 0, hi = 1;  // in axis units (log10 for log axes)
  double to_unit(double v) const { return log ? std::log10(v) : v; }
  bool usable(double v) const { return std::isfinite(v) && (!log || v > 0); }
  // Expands [lo, hi] to tidy bounds and returns the tick values (data units).
  std::vector<double> ticks() {
    std::vector<double> t;
    if (hi - lo < 1e-12) {
      lo -= log ? 0.5 : (std::fabs(lo) > 0 ? 0.1 * std::fabs(lo) : 1);
      hi += log ? 0.5 : (std::fabs(hi) > 0 ? 0.1 * std::fabs(hi) : 1);
    }
    if (log) {
      lo = std::floor(lo + 1e-9);
      hi = std::ceil(hi - 1e-9);
      const bool dense = hi - lo <= 2;
      for (int e = int(lo); e <= int(hi); ++e)
        for (int m : dense ? std::vector<int>{1, 2, 5} : std::vector<int>{1}) {
          const double v = m * std::pow(10.0, e);
          if (std::log10(v) <= hi + 1e-9) t.push_back(v);
        }
      return t;
    }
    const double span = hi - lo;
    const double raw = span / 5;
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    double step = mag;
    for (double m : {1.0, 2.0, 5.0, 10.0})
      if (m * mag >= raw) {
        step = m * mag;
        break;
      }
    lo = std::floor(lo / step + 1e-9) * step;
    hi = std::ceil(hi / step - 1e-9) * step;
    for (double v = lo; v <= hi + step * 1e-6; v += step)
      t.push_back(std::fabs(v) < step * 1e-9 ? 0 : v);
    return t;
  }
};

}  // namespace

const char* chart_colour(size_t i) {
  static const char* palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                  "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};
  return palette[i % (sizeof palette / sizeof palette[0])];
}

namespace {

// The plot area of a chart and its axes, fitted to the drawable points.
struct Plot {
  double left = 78, right = 190, top = 40, bottom = 58;
  double pw = 0, ph = 0;
  Axis ax, ay;
  double px(double x) const { return left + (ax.to_unit(x) - ax.lo) / (ax.hi - ax.lo) * pw; }
  double py(double y) const { return top + ph - (ay.to_unit(y) - ay.lo) / (ay.hi - ay.lo) * ph; }
  bool usable(double x, double y) const { return ax.usable(x) && ay.usable(y); }
};

// Sets the axes' ranges from the points and reference lines; false when nothing is drawable.
bool fit_axes(const Chart& c, Plot& p) {
  bool any = false;
  double xlo = 0, xhi = 0, ylo = 0, yhi = 0;
  auto take = [&](double x, double y) {
    const double ux = p.ax.to_unit(x), uy = p.ay.to_unit(y);
    if (!any) {
      xlo = xhi = ux;
      ylo = yhi = uy;
      any = true;
    }
    xlo = std::min(xlo, ux);
    xhi = std::max(xhi, ux);
    ylo = std::min(ylo, uy);
    yhi = std::max(yhi, uy);
  };
  for (const ChartSeries& s : c.series)
    for (size_t k = 0; k < s.x.size() && k < s.y.size(); ++k)
      if (p.usable(s.x[k], s.y[k])) take(s.x[k], s.y[k]);
  if (any)
    for (const ChartLine& l : c.lines)
      if (p.ay.usable(l.y)) {
        ylo = std::min(ylo, p.ay.to_unit(l.y));
        yhi = std::max(yhi, p.ay.to_unit(l.y));
      }
  if (!p.ay.log && any) ylo = std::min(ylo, 0.0);
  p.ax.lo = xlo;
  p.ax.hi = xhi;
  p.ay.lo = ylo;
  p.ay.hi = yhi;
  return any;
}

void grid_and_labels(const Chart& c, const Plot& p, const std::vector<double>& xt,
                     const std::vector<double>& yt, std::ostringstream& o) {
  for (double v : xt) {
    const double X = p.px(v);
    o << "<line x1=\"" << fmt(X) << "\" y1=\"" << fmt(p.top) << "\" x2=\"" << fmt(X) << "\" y2=\""
      << fmt(p.top + p.ph) << "\" stroke=\"#ddd\"/>\n"
      << "<text x=\"" << fmt(X) << "\" y=\"" << fmt(p.top + p.ph + 16)
      << "\" text-anchor=\"middle\">" << esc(tick_text(v)) << "</text>\n";
  }
  for (double v : yt) {
    const double Y = p.py(v);
    o << "<line x1=\"" << fmt(p.left) << "\" y1=\"" << fmt(Y) << "\" x2=\"" << fmt(p.left + p.pw)
      << "\" y2=\"" << fmt(Y) << "\" stroke=\"#ddd\"/>\n"
      << "<text x=\"" << fmt(p.left - 6) << "\" y=\"" << fmt(Y + 4) << "\" text-anchor=\"end\">"
      << esc(tick_text(v)) << "</text>\n";
  }
  o << "<text x=\"" << fmt(p.left + p.pw / 2) << "\" y=\"" << fmt(c.height - 14)
    << "\" text-anchor=\"middle\">" << esc(c.x_label) << "</text>\n"
    << "<text transform=\"translate(18," << fmt(p.top + p.ph / 2)
    << ") rotate(-90)\" text-anchor=\"middle\">" << esc(c.y_label) << "</text>\n";
  for (const ChartLine& l : c.lines) {
    if (!p.ay.usable(l.y)) continue;
    const double Y = p.py(l.y);
    o << "<line x1=\"" << fmt(p.left) << "\" y1=\"" << fmt(Y) << "\" x2=\"" << fmt(p.left + p.pw)
      << "\" y2=\"" << fmt(Y) << "\" stroke=\"#000\" stroke-dasharray=\"2,3\"/>\n"
      << "<text x=\"" << fmt(p.left + 4) << "\" y=\"" << fmt(Y - 4) << "\" font-size=\"10\">"
      << esc(l.label) << "</text>\n";
  }
}

// Series number i: its polyline, points with labels, and its legend entry.
void series(const ChartSeries& s, size_t i, const Plot& p, std::ostringstream& o) {
  const std::string col = s.colour.empty() ? chart_colour(i) : s.colour;
  std::ostringstream pts;
  int n = 0;
  for (size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
    if (!p.usable(s.x[k], s.y[k])) continue;
    pts << (n++ ? " " : "") << fmt(p.px(s.x[k])) << "," << fmt(p.py(s.y[k]));
  }
  if (n > 1)
    o << "<polyline fill=\"none\" stroke=\"" << col << "\" stroke-width=\"1.8\""
      << (s.dashed ? " stroke-dasharray=\"6,3\"" : "") << " points=\"" << pts.str() << "\"/>\n";
  for (size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
    if (!p.usable(s.x[k], s.y[k])) continue;
    o << "<circle cx=\"" << fmt(p.px(s.x[k])) << "\" cy=\"" << fmt(p.py(s.y[k]))
      << "\" r=\"3\" fill=\"" << col << "\"/>\n";
    if (k < s.labels.size() && !s.labels[k].empty())
      o << "<text x=\"" << fmt(p.px(s.x[k]) + 5) << "\" y=\"" << fmt(p.py(s.y[k]) - 5)
        << "\" font-size=\"9\" fill=\"" << col << "\">" << esc(s.labels[k]) << "</text>\n";
  }
  const double ly = p.top + 8 + 18 * double(i);
  o << "<line x1=\"" << fmt(p.left + p.pw + 12) << "\" y1=\"" << fmt(ly) << "\" x2=\""
    << fmt(p.left + p.pw + 36) << "\" y2=\"" << fmt(ly) << "\" stroke=\"" << col
    << "\" stroke-width=\"2\"" << (s.dashed ? " stroke-dasharray=\"6,3\"" : "") << "/>\n"
    << "<text x=\"" << fmt(p.left + p.pw + 42) << "\" y=\"" << fmt(ly + 4) << "\">" << esc(s.name)
    << "</text>\n";
}

}  // namespace

std::string svg_chart(const Chart& c) {
  Plot p;
  p.pw = c.width - p.left - p.right, p.ph = c.height - p.top - p.bottom;
  p.ax.log = c.log_x;
  p.ay.log = c.log_y;
  const bool any = fit_axes(c, p);
  const std::vector<double> xt = any ? p.ax.ticks() : std::vector<double>{};
  const std::vector<double> yt = any ? p.ay.ticks() : std::vector<double>{};

  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << c.width
    << "\" height=\"" << c.height << "\" viewBox=\"0 0 " << c.width << " " << c.height
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect x=\"0\" y=\"0\" width=\"" << c.width << "\" height=\"" << c.height
    << "\" fill=\"white\"/>\n"
    << "<text x=\"" << fmt(p.left + p.pw / 2)
    << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" << esc(c.title) << "</text>\n";
  o << "<rect x=\"" << fmt(p.left) << "\" y=\"" << fmt(p.top) << "\" width=\"" << fmt(p.pw)
    << "\" height=\"" << fmt(p.ph) << "\" fill=\"none\" stroke=\"#444\"/>\n";
  if (!any) {
    o << "<text x=\"" << fmt(p.left + p.pw / 2) << "\" y=\"" << fmt(p.top + p.ph / 2)
      << "\" text-anchor=\"middle\" fill=\"#888\">no data</text>\n</svg>\n";
    return o.str();
  }
  grid_and_labels(c, p, xt, yt, o);
  for (size_t i = 0; i < c.series.size(); ++i) series(c.series[i], i, p, o);
  o << "</svg>\n";
  return o.str();
}

}  // namespace catoptric::bench
