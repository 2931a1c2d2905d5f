#include "pdf/driver_pdf.hpp"

#include <cairo-pdf.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "common/device_path.hpp"
#include "common/field_tiles.hpp"
#include "common/paint_plan.hpp"
#include "common/vector_page.hpp"
#include "forest/mesh_tree.hpp"
#include "pdf/function_shadings.hpp"

namespace catoptric::drivers {

namespace {

using forest::Colour;
using forest::Point;

// Cairo writes points to 1/256 pt; paths may be simplified by no less than that.
constexpr double kPathFloor = 1.0 / 256;  // pt

double clamp01(double v) {
  return v > 0 ? (v < 1 ? v : 1) : 0;
}  // also maps NaN to 0

cairo_status_t write_to_output(void* closure, const unsigned char* data, unsigned int length) {
  try {
    static_cast<OutputFile*>(closure)->write(data, length);
    return CAIRO_STATUS_SUCCESS;
  } catch (...) {
    return CAIRO_STATUS_WRITE_ERROR;
  }
}

cairo_status_t write_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void check(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("pdf driver: ") + what + ": " +
                             cairo_status_to_string(status));
}

void set_colour(cairo_t* cr, const Colour& c) {
  cairo_set_source_rgb(cr, clamp01(c.r), clamp01(c.g), clamp01(c.b));
}

// To 1/1000 (within 0.13/255 of the colour), which Cairo writes in at most five characters
// instead of eight: for the fast cells, thousands of one-unit squares of a phong field, that
// makes the file 40 % smaller (phong-pair at 640 x 480: 66 -> 42 KB).
void set_colour_thousandths(cairo_t* cr, const Colour& c) {
  auto round = [](double v) { return std::round(clamp01(v) * 1000) / 1000; };
  cairo_set_source_rgb(cr, round(c.r), round(c.g), round(c.b));
}

// Loops as the device sees them (common/device_path.hpp), within `tol` pt; a line that
// closes a loop is implied by the close.
void add_loops(cairo_t* cr, const VectorPage& page, double tol,
               const std::vector<std::vector<forest::Bezier>>& loops) {
  for (const std::vector<forest::Bezier>& l : loops) {
    if (l.empty()) continue;
    const DeviceLoop loop = device_loop(page, l.data(), l.size(), tol);
    cairo_move_to(cr, loop.start.x, loop.start.y);
    for (size_t i = 0; i < loop.segments.size(); ++i) {
      const DeviceSegment& s = loop.segments[i];
      if (!s.line)
        cairo_curve_to(cr, s.c1.x, s.c1.y, s.c2.x, s.c2.y, s.end.x, s.end.y);
      else if (i + 1 < loop.segments.size())
        cairo_line_to(cr, s.end.x, s.end.y);
    }
    cairo_close_path(cr);
  }
}

// The patch's colour field as one Cairo mesh pattern: a Coons patch per mesh element.
cairo_pattern_t* mesh_pattern(const VectorPage& page, const forest::Patch& patch) {
  cairo_pattern_t* mesh = cairo_pattern_create_mesh();
  std::vector<forest::CoonsPatch> scratch;
  for (const forest::CoonsPatch& cp : forest::patch_mesh(patch, scratch)) {
    cairo_mesh_pattern_begin_patch(mesh);
    const Point s = page.map(cp.edges[0].p[0]);
    cairo_mesh_pattern_move_to(mesh, s.x, s.y);
    for (int k = 0; k < 4; ++k) {
      const Point p1 = page.map(cp.edges[k].p[1]), p2 = page.map(cp.edges[k].p[2]);
      const Point p3 = page.map(cp.edges[(k + 1) % 4].p[0]);  // close exactly
      cairo_mesh_pattern_curve_to(mesh, p1.x, p1.y, p2.x, p2.y, p3.x, p3.y);
    }
    for (int k = 0; k < 4; ++k)
      cairo_mesh_pattern_set_corner_color_rgb(mesh, k, clamp01(cp.corners[k].r),
                                              clamp01(cp.corners[k].g), clamp01(cp.corners[k].b));
    cairo_mesh_pattern_end_patch(mesh);
  }
  return mesh;
}

// A phong shape's placeholder: a mesh over the shape's box in its mean colour, which Cairo
// writes as a pattern fill that function_shadings.hpp replaces by the node's exact field.
cairo_pattern_t* placeholder(const VectorPage& page, const FieldFill& fill, const Colour& colour) {
  cairo_pattern_t* mesh = cairo_pattern_create_mesh();
  cairo_mesh_pattern_begin_patch(mesh);
  const Point a = page.map({fill.x0, fill.y0}), b = page.map({fill.x1, fill.y1});
  cairo_mesh_pattern_move_to(mesh, a.x, a.y);
  cairo_mesh_pattern_line_to(mesh, b.x, a.y);
  cairo_mesh_pattern_line_to(mesh, b.x, b.y);
  cairo_mesh_pattern_line_to(mesh, a.x, b.y);
  for (int k = 0; k < 4; ++k)
    cairo_mesh_pattern_set_corner_color_rgb(mesh, k, clamp01(colour.r), clamp01(colour.g),
                                            clamp01(colour.b));
  cairo_mesh_pattern_end_patch(mesh);
  return mesh;
}

// The shading's domain: the shape's box (its control points), grown by two device units.
// poppler and MuPDF paint a function shading only on the device pixels its domain covers
// whole: grown by a thousandth of the shape, as before, a ball of PyMOL's il2.pdb 9 px
// across lost its top row of pixels (the outline at y = 53.04 device units, the domain from
// 53.03: row 53 went unpainted), and at depth 0 10% of il2's pixels were more than 16/255 off
// the png driver in poppler. The field is evaluated there only for pixels the shape's outline
// crosses, weighed by their coverage.
FieldFill field_fill(const PaintShape& shape, const VectorPage& page) {
  FieldFill fill{shape.node, HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL};
  for (const auto& loop : shape.loops)
    for (const forest::Bezier& b : loop)
      for (const Point& p : b.p)
        fill.x0 = std::min(fill.x0, p.x), fill.x1 = std::max(fill.x1, p.x),
        fill.y0 = std::min(fill.y0, p.y), fill.y1 = std::max(fill.y1, p.y);
  const double m = 1e-3 * std::max(fill.x1 - fill.x0, fill.y1 - fill.y0);
  const double mx = std::max(m, 2 / std::fabs(page.scale)), my = std::max(m, 2 / std::fabs(page.scale_y));
  fill.x0 -= mx, fill.x1 += mx, fill.y0 -= my, fill.y1 += my;
  return fill;
}

// A small phong shape's field as one linear gradient, when one is within the tiles' tolerance
// (2/255) of the field over the shape (common/field_tiles.hpp: the fit the SVG driver makes per
// tile); null otherwise, and for shapes over kGradientShapeMax device units across, which get
// the exact function shading (and the fast cells, below). A molecule's reflections are
// thousands of shapes a few points across, where a PostScript program costs about 900 bytes and
// MuPDF samples each on a 32 x 32 grid; a gradient costs a fraction of that and every viewer
// draws it natively (docs/drivers.md, "pdf, small phong shapes").
constexpr double kGradientShapeMax = 24;
std::optional<GradientTile> small_shape_tile(const forest::Forest& f, const VectorPage& page, const PaintShape& shape) {
  double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = HUGE_VAL, y1 = -HUGE_VAL;
  for (const auto& loop : shape.loops)
    for (const forest::Bezier& b : loop)
      for (const Point& p : b.p) {
        const Point d = page.map(p);
        x0 = std::min(x0, d.x), x1 = std::max(x1, d.x), y0 = std::min(y0, d.y), y1 = std::max(y1, d.y);
      }
  if (!(x1 - x0 <= kGradientShapeMax && y1 - y0 <= kGradientShapeMax)) return std::nullopt;
  TileOptions o;
  o.max_stops = 2;
  std::vector<GradientTile> tiles = shape_field_tiles(f, page, shape, o);
  if (tiles.size() != 1) return std::nullopt;
  return std::move(tiles[0]);
}

// Where a phong shape's field changes by more than this across a device unit (per channel), the
// unit is also painted flat in its mean colour over the function shading (field_tiles.hpp's
// fast cells). poppler samples a shading at the pixel's corner, which for a field linear on the
// pixel is half its range from the pixel's mean, and MuPDF interpolates it from a 32 x 32 grid
// over the shape; so where the field is left to the shading, poppler at the page's own
// resolution is within 3/255 of the pixel's mean, and with the forest's colour tolerance (1/255,
// which the png driver's picture has) within the 4/255 of issue 13's colour bar. Only cells
// wholly inside the shape: the shape's outline is anti-aliased once, by the shading's fill, and
// a cell's edges lie over the field itself (docs/drivers.md, "pdf, fast cells"; random-13 in
// poppler 98.07 -> 99.43 % of pixels within 4/255, MuPDF 98.77 -> 99.62 %). Only with
// --pdf-fast-cells: drawn finer than the page's own resolution (zoomed, on a high-density screen,
// printed) the cells show as steps, where the shading alone is smooth and the viewers' sampling
// error shrinks with the pixel.
constexpr double kFastCellRange = 6.0 / 255;

// How a phong shape is drawn: one linear gradient (a small shape that one fits), or the function
// shading (with the shape's fast cells over it, if asked for).
struct FieldDrawing {
  std::optional<GradientTile> gradient;
  std::vector<GradientTile> fast_cells;
};

FieldDrawing field_drawing(const forest::Forest& f, const VectorPage& page, const PaintShape& shape,
                           bool fast_cells) {
  FieldDrawing d;
  d.gradient = small_shape_tile(f, page, shape);
  if (!d.gradient && fast_cells) d.fast_cells = shape_fast_cells(f, page, shape, kFastCellRange);
  return d;
}

cairo_pattern_t* gradient_pattern(const GradientTile& t) {
  cairo_pattern_t* g = cairo_pattern_create_linear(t.from.x, t.from.y, t.to.x, t.to.y);
  for (const GradientStop& s : t.stops)
    cairo_pattern_add_color_stop_rgb(g, s.offset, clamp01(s.colour.r), clamp01(s.colour.g), clamp01(s.colour.b));
  cairo_pattern_set_extend(g, CAIRO_EXTEND_PAD);
  return g;
}

// A limb estimate over its mirror's field (forest/estimate_blend.hpp): Cairo writes the
// operators as PDF blend modes (/BM /Multiply, /Screen).
void fill_blended(cairo_t* cr, const forest::EstimateBlend& b) {
  if (b.multiply) {
    cairo_set_operator(cr, CAIRO_OPERATOR_MULTIPLY);
    set_colour(cr, b.multiply_by);
    if (b.screen)
      cairo_fill_preserve(cr);
    else
      cairo_fill(cr);
  }
  if (b.screen) {
    cairo_set_operator(cr, CAIRO_OPERATOR_SCREEN);
    set_colour(cr, b.screen_with);
    cairo_fill(cr);
  }
  if (!b.multiply && !b.screen) cairo_new_path(cr);
  cairo_set_operator(cr, CAIRO_OPERATOR_OVER);
}

// The picture in the painter's plan (common/paint_plan.hpp): whole regions in order, each
// boundary anti-aliased once. Phong shapes get placeholders, listed in `fills`.
void draw_plan(cairo_t* cr, const forest::Forest& f, const VectorPage& page,
               const DriverOptions& options, std::vector<FieldFill>& fills) {
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
  const PaintPlan plan = paint_plan(
      f, f.shading.has_value(),
      options.flat_estimates ? EstimatePaint::kFlat : EstimatePaint::kOverMirror, 1 / page.scale);
  const double tol = path_tolerance(f, page, kPathFloor);
  if (options.progress) report_plan(plan);
  // The small phong shapes' gradients and the others' fast cells, found on the worker threads.
  auto field_shape = [&](const PaintShape& sh) { return !sh.cell && plan.phong && !sh.flat; };
  ShapeBatches<FieldDrawing> drawings(plan.shapes, options.threads, [&](const PaintShape& sh) {
    return field_shape(sh) ? field_drawing(f, page, sh, options.pdf_fast_cells) : FieldDrawing{};
  });
  size_t fast_cells = 0;
  for (size_t i = 0; i < plan.shapes.size(); ++i) {
    const PaintShape& shape = plan.shapes[i];
    add_loops(cr, page, tol, shape.loops);
    // Cairo writes no fill for a path that encloses nothing (a shape of slivers collapsed to a
    // line on the page), so neither may the plan: the placeholders are matched to fills in order.
    double x0, y0, x1, y1;
    cairo_fill_extents(cr, &x0, &y0, &x1, &y1);
    if (!(x1 > x0 && y1 > y0)) {
      cairo_new_path(cr);
      continue;
    }
    cairo_pattern_t* pattern = nullptr;
    if (shape.cell && !shape.cell->colour.is_constant()) {
      pattern = mesh_pattern(page, *shape.cell);  // per cell: the Coons mesh itself
    } else if (field_shape(shape)) {
      // (Cairo writes a gradient fill with the `sh` operator, not as a pattern fill, so the
      // placeholders stay matched to `fills` in order.)
      const std::optional<GradientTile>& t = drawings.at(i).gradient;
      if (t) pattern = gradient_pattern(*t);
      if (!pattern) {
        fills.push_back(field_fill(shape, page));
        pattern = placeholder(page, fills.back(), shape.colour);
      }
    }
    if (pattern) {
      cairo_set_source(cr, pattern);
      cairo_fill(cr);
      cairo_pattern_destroy(pattern);
    } else if (shape.blend) {
      fill_blended(cr, shape.blend_fills);
    } else {
      set_colour(cr, shape.colour);
      cairo_fill(cr);
    }
    // Solid fills: no pattern, so the placeholders stay matched to `fills`. Tiles are in a y-down
    // frame (field_tiles.hpp), as Cairo's device space is.
    if (field_shape(shape))
      for (const GradientTile& c : drawings.at(i).fast_cells) {
        set_colour_thousandths(cr, c.stops.front().colour);
        cairo_rectangle(cr, c.x0, c.y0, c.x1 - c.x0, c.y1 - c.y0);
        cairo_fill(cr);
        ++fast_cells;
      }
  }
  if (options.progress && fast_cells > 0)
    std::fprintf(stderr, "pdf: %zu fast cells painted flat over their shadings\n", fast_cells);
}

}  // namespace

void draw_pdf_cairo(ForestSource& source, const DriverOptions& options, OutputFile& out) {
  const forest::Forest& f = source.forest_compact();
  // PDF user space: points, y up in PDF but Cairo's device space has y down.
  const VectorPage page = vector_page(f, options, {72.0, true, "", 72.0});
  // Phong forests go through memory: their placeholders are replaced before the file is written.
  const bool fields = f.shading.has_value() && !options.outlines;
  std::string held;
  cairo_surface_t* surface =
      fields ? cairo_pdf_surface_create_for_stream(write_to_string, &held, page.page_w, page.page_h)
             : cairo_pdf_surface_create_for_stream(write_to_output, &out, page.page_w, page.page_h);
  std::unique_ptr<cairo_surface_t, void (*)(cairo_surface_t*)> surface_guard(surface,
                                                                             cairo_surface_destroy);
  check(cairo_surface_status(surface), "creating the surface");
  cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, "catoptric");
  cairo_t* cr = cairo_create(surface);
  std::unique_ptr<cairo_t, void (*)(cairo_t*)> cr_guard(cr, cairo_destroy);

  // The background fills the whole page, as the raster drivers fill their whole device;
  // the picture is clipped to its rectangle.
  cairo_rectangle(cr, 0, 0, page.page_w, page.page_h);
  if (options.outlines)
    cairo_set_source_rgb(cr, 1, 1, 1);
  else
    set_colour(cr, f.background);
  cairo_fill(cr);
  cairo_rectangle(cr, page.pic_x0, page.pic_y0, page.pic_x1 - page.pic_x0,
                  page.pic_y1 - page.pic_y0);
  cairo_clip(cr);
  std::vector<FieldFill> fills;
  if (options.outlines) {
    // Hairlines of 1/4 pt: thin enough for dense forests, visible when zoomed.
    cairo_set_line_width(cr, 0.25);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_source_rgb(cr, 0, 0, 0);
    const double tol = path_tolerance(f, page, kPathFloor);
    for (const forest::Patch& patch : f.subdivision) {
      for (const forest::Loop& l : patch.boundary) add_loops(cr, page, tol, {l.segments});
      cairo_stroke(cr);
    }
  } else {
    draw_plan(cr, f, page, options, fills);
  }
  check(cairo_status(cr), "drawing");
  cr_guard.reset();
  cairo_surface_finish(surface);
  check(cairo_surface_status(surface), "writing");
  if (!fields) return;
  const std::string pdf = fills.empty() ? held : add_function_shadings(held, f, fills, page);
  out.write(pdf.data(), pdf.size());
}

}  // namespace catoptric::drivers
