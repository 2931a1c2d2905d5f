#include "pdf/vector_page.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "util/error.hpp"

namespace catoptric::drivers {

void page_size_mm(const std::string& page_in, double& w_mm, double& h_mm) {
  std::string page;
  for (char c : page_in) page += char(std::tolower(static_cast<unsigned char>(c)));
  bool landscape = false;
  for (const char* suffix : {"-landscape", "_landscape", "l"}) {
    const std::string s(suffix);
    if (page.size() > s.size() && page.compare(page.size() - s.size(), s.size(), s) == 0 &&
        (s != "l" || page.rfind("a", 0) == 0)) {
      page.resize(page.size() - s.size());
      landscape = true;
      break;
    }
  }
  struct Named {
    const char* name;
    double w, h;
  };
  static const Named named[] = {{"a5", 148, 210}, {"a4", 210, 297}, {"a3", 297, 420},
                                {"a2", 420, 594}, {"a1", 594, 841}, {"a0", 841, 1189},
                                {"letter", 215.9, 279.4}, {"legal", 215.9, 355.6}};
  bool found = false;
  for (const Named& n : named)
    if (page == n.name) w_mm = n.w, h_mm = n.h, found = true;
  if (!found) {
    double w = 0, h = 0;
    char unit[8] = {0};
    int used = 0;
    if (std::sscanf(page.c_str(), "%lfx%lf%7[a-z]%n", &w, &h, unit, &used) == 3 &&
        used == int(page.size()) && w > 0 && h > 0) {
      const std::string u(unit);
      const double k = u == "mm" ? 1 : u == "cm" ? 10 : u == "in" ? 25.4 : u == "pt" ? 25.4 / 72 : 0;
      if (k > 0) w_mm = w * k, h_mm = h * k, found = true;
    }
  }
  if (!found)
    throw InputError("--page: " + page_in +
                     ": unknown page (a0-a5, letter, legal, optionally -landscape, or WxH with "
                     "mm, cm, in or pt, e.g. 210x297mm)");
  if (landscape && w_mm < h_mm) std::swap(w_mm, h_mm);
}

VectorPage vector_page(const forest::Forest& f, const DriverOptions& o, const DeviceUnits& u) {
  const double dpi = o.dpi > 0 ? o.dpi : u.default_dpi;
  const double aspect = double(f.image_width) / double(f.image_height);  // = w / h
  VectorPage p;
  p.y_down = u.y_down;
  // Picture size in device units when not fitted: its raster size at dpi.
  double pic_w = (o.width_px > 0 ? o.width_px : double(f.image_width)) * u.per_inch / dpi;
  double pic_h = (o.height_px > 0 ? o.height_px : double(f.image_height)) * u.per_inch / dpi;
  if (o.width_px > 0 && o.height_px <= 0) pic_h = pic_w / aspect;
  if (o.height_px > 0 && o.width_px <= 0) pic_w = pic_h * aspect;
  const std::string page = !o.page.empty() ? o.page : (o.width_px > 0 || o.height_px > 0) ? "" : u.default_page;
  const double margin = o.margin_mm * u.per_inch / 25.4;
  if (!page.empty()) {
    double w_mm = 0, h_mm = 0;
    page_size_mm(page, w_mm, h_mm);
    p.page_w = w_mm * u.per_inch / 25.4;
    p.page_h = h_mm * u.per_inch / 25.4;
  } else {
    p.page_w = pic_w + 2 * margin;
    p.page_h = pic_h + 2 * margin;
  }
  const double room_w = p.page_w - 2 * margin, room_h = p.page_h - 2 * margin;
  if (!(room_w > 0 && room_h > 0)) throw InputError("--margin: leaves no room on the page");
  if (o.fit || page.empty()) {
    // Largest picture of the forest's aspect inside the room.
    pic_w = std::min(room_w, room_h * aspect);
    pic_h = pic_w / aspect;
  } else {
    pic_h = pic_w / aspect;  // keep the aspect exactly
  }
  p.scale = pic_h / (2 * f.camera.half_height);
  p.origin_x = p.page_w / 2;
  p.origin_y = p.page_h / 2;
  p.pic_x0 = p.origin_x - pic_w / 2;
  p.pic_x1 = p.origin_x + pic_w / 2;
  p.pic_y0 = p.origin_y - pic_h / 2;
  p.pic_y1 = p.origin_y + pic_h / 2;
  return p;
}

}  // namespace catoptric::drivers
