#include "common/page_geometry.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>

#include "core/aspect.hpp"
#include "core/error.hpp"

namespace catoptric::drivers {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

double parse_positive(const std::string& s, const std::string& page) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !(v > 0) || !(v < 1e5) || std::isspace((unsigned char)s[0]))
    throw InputError("--page: expected a positive size in \"" + page + "\"");
  return v;
}

}  // namespace

void parse_page_size(const std::string& page, double& w_in, double& h_in) {
  const std::string p = lower(page);
  struct Named {
    const char* name;
    double w, h;
    bool mm;
  };
  static const Named kNamed[] = {{"a3", 297, 420, true},
                                 {"a4", 210, 297, true},
                                 {"a5", 148, 210, true},
                                 {"letter", 8.5, 11, false},
                                 {"legal", 8.5, 14, false}};
  for (const Named& n : kNamed)
    if (p == n.name) {
      w_in = n.mm ? n.w / 25.4 : n.w, h_in = n.mm ? n.h / 25.4 : n.h;
      return;
    }
  double unit = 0;
  std::string body;
  for (auto [suffix, per_in] : {std::pair{"mm", 25.4}, {"cm", 2.54}, {"in", 1.0}})
    if (p.size() > 2 && p.compare(p.size() - 2, 2, suffix) == 0)
      unit = per_in, body = p.substr(0, p.size() - 2);
  const auto x = body.find('x');
  if (unit == 0 || x == std::string::npos)
    throw InputError(
        "--page: unknown page \"" + page +
        "\" (known: a3, a4, a5, letter, legal, or WxH with mm, cm or in, e.g. 210x297mm)");
  w_in = parse_positive(body.substr(0, x), page) / unit;
  h_in = parse_positive(body.substr(x + 1), page) / unit;
}

double resolve_dpi(const DriverOptions& opt, double default_dpi) {
  if (!(opt.dpi >= 0)) throw InputError("--dpi: must be positive, got " + std::to_string(opt.dpi));
  const double dpi = opt.dpi > 0 ? opt.dpi : default_dpi;
  if (!(dpi > 0) || dpi > 1e5) throw InputError("--dpi: must be in (0, 100000]");
  return dpi;
}

PageGeometry resolve_page(const forest::Forest& header, const DriverOptions& opt,
                          double default_dpi) {
  PageGeometry g;
  g.dpi = resolve_dpi(opt, default_dpi);
  if (opt.width_px > 0 || opt.height_px > 0) {
    if (!opt.page.empty()) throw InputError("--size and --page: give one of them, not both");
    g.width_px = opt.width_px, g.height_px = opt.height_px;
  } else if (!opt.page.empty()) {
    double w_in = 0, h_in = 0;
    parse_page_size(opt.page, w_in, h_in);
    g.width_px = int(std::lround(std::min(w_in * g.dpi, 1e9)));
    g.height_px = int(std::lround(std::min(h_in * g.dpi, 1e9)));
  } else {
    g.width_px = int(header.image_width), g.height_px = int(header.image_height);
  }
  if (g.width_px < 1 || g.height_px < 1 || g.width_px > kMaxDevicePixels ||
      g.height_px > kMaxDevicePixels)
    throw InputError("--size/--page: device of " + std::to_string(g.width_px) + "x" +
                     std::to_string(g.height_px) + " pixels is outside 1.." +
                     std::to_string(kMaxDevicePixels));
  const double w = header.camera.half_width, h = header.camera.half_height;
  if (!(w > 0) || !(h > 0)) throw InputError("forest: image plane half-size must be positive");
  const double margin = opt.margin_mm / 25.4 * g.dpi;
  if (!(margin >= 0)) throw InputError("--margin: must be >= 0");
  const double avail_w = g.width_px - 2 * margin, avail_h = g.height_px - 2 * margin;
  if (!(avail_w > 0) || !(avail_h > 0))
    throw InputError("--margin: " + std::to_string(opt.margin_mm) +
                     " mm leaves no room on the page");
  const double native = header.image_height / (2 * h);  // the forest's own raster
  const double fit_scale = std::min(avail_w / (2 * w), avail_h / (2 * h));
  g.map.scale = opt.fit ? fit_scale : native;
  g.map.ox = 0.5 * g.width_px;
  g.map.oy = 0.5 * g.height_px;
  // A --size device within a pixel of the picture's aspect (what `render --size` accepts) is
  // filled exactly, as the spec's pixel grid fills a raster of another resolution: letterboxed,
  // it would leave a sub-pixel sliver of background at two edges and differ from rt there.
  const bool size_given = opt.width_px > 0 || opt.height_px > 0;
  if (size_given && opt.fit && margin == 0 && keeps_aspect(g.width_px, g.height_px, w / h)) {
    g.map.scale = g.width_px / (2 * w);
    g.map.y_stretch = (g.height_px / (2 * h)) / g.map.scale;
  }
  g.pic_x0 = g.map.ox - g.map.scale * w, g.pic_x1 = g.map.ox + g.map.scale * w;
  g.pic_y0 = g.map.oy - g.map.scale_y() * h, g.pic_y1 = g.map.oy + g.map.scale_y() * h;
  return g;
}

}  // namespace catoptric::drivers
