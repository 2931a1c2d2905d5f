#include "common/vector_page.hpp"

#include "common/page_geometry.hpp"

namespace catoptric::drivers {

VectorPage vector_page(const forest::Forest& f, const DriverOptions& o, const DeviceUnits& u) {
  DriverOptions opt = o;
  const bool size_given = o.width_px > 0 || o.height_px > 0;
  if (!size_given && opt.page.empty() && u.default_page && *u.default_page)
    opt.page = u.default_page;
  // Sizes in px use the driver's px-per-inch; pages are resolved on a grid of 1/100 pt or px
  // (whole plotter units) so rounding to whole "pixels" does not move the page edge visibly.
  double default_dpi = u.default_dpi;
  if (!size_given && !opt.page.empty() && !(o.dpi > 0))
    default_dpi = u.per_inch * (u.per_inch < 200 ? 100 : 1);
  const PageGeometry g = resolve_page(f, opt, default_dpi);
  const double k = u.per_inch / g.dpi;  // device units per resolved pixel
  VectorPage p;
  p.y_down = u.y_down;
  p.page_w = g.width_px * k;
  p.page_h = g.height_px * k;
  p.scale = g.map.scale * k;
  p.scale_y = g.map.scale_y() * k;
  p.origin_x = g.map.ox * k;
  // resolve_page's map has rows growing downwards; flip for y-up devices.
  p.origin_y = u.y_down ? g.map.oy * k : p.page_h - g.map.oy * k;
  p.pic_x0 = g.pic_x0 * k, p.pic_x1 = g.pic_x1 * k;
  p.pic_y0 = u.y_down ? g.pic_y0 * k : p.page_h - g.pic_y1 * k;
  p.pic_y1 = u.y_down ? g.pic_y1 * k : p.page_h - g.pic_y0 * k;
  return p;
}

}  // namespace catoptric::drivers
