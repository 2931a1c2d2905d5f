#include "svg/driver_svg.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "common/coons_pieces.hpp"
#include "common/device_path.hpp"
#include "common/field_tiles.hpp"
#include "common/paint_plan.hpp"
#include "common/vector_page.hpp"
#include "forest/mesh_tree.hpp"
#include "svg/svg_fields.hpp"
#include "svg/svg_text.hpp"

namespace catoptric::drivers {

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

namespace {

// The document's start: the svg element, the picture's clip rectangle, the background.
std::string svg_head(const forest::Forest& f, const VectorPage& page,
                     const DriverOptions& options) {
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
  return s;
}

// The shapes in painter's order (common/paint_plan.hpp), or in outlines mode every cell's
// boundary; `fields` is set when phong shapes are painted with their nodes' whole fields, and
// `over_mirror` when blended estimates lie over their mirrors' shapes (PaintPlan).
std::vector<PaintShape> svg_shapes(const forest::Forest& f, const VectorPage& page,
                                   const DriverOptions& options, bool& fields, bool& over_mirror) {
  std::vector<PaintShape> shapes;
  fields = over_mirror = false;
  if (options.outlines) {
    for (const forest::Patch& cell : f.subdivision) {
      PaintShape o;
      o.node = cell.node;
      o.paint_level = f.nodes.at(cell.node).level;
      for (const forest::Loop& l : cell.boundary) o.loops.push_back(l.segments);
      shapes.push_back(std::move(o));
    }
  } else {
    // A blended estimate is its mirror's field over its piece with the blend applied: opaque,
    // so where its pieces are device pixels it is laid out as a shape of its own, like a flat
    // one, and its mirror's edge is not painted under its own (common/paint_plan.hpp).
    PaintPlan plan = paint_plan(
        f, f.shading.has_value(),
        options.flat_estimates ? EstimatePaint::kFlat : EstimatePaint::kOpaque, 1 / page.scale);
    if (options.progress) report_plan(plan);
    shapes = std::move(plan.shapes);
    fields = plan.phong;
    over_mirror = plan.estimates_over_mirror;
  }
  std::stable_sort(shapes.begin(), shapes.end(), [&](const PaintShape& a, const PaintShape& b) {
    return a.paint_level < b.paint_level;
  });
  return shapes;
}

// A phong cell of the per-cell plan: the region in its mean colour, then its mesh's flat pieces
// clipped to it, each stroked 1 px wide in its own colour against conflation between pieces.
void append_cell_pieces(std::string& s, const forest::Forest& f, const VectorPage& page,
                        const forest::Patch& cell, const std::string& id, const std::string& d,
                        std::set<std::string>& used) {
  // Pieces within piece_tolerance, or one device unit across (docs/drivers.md).
  const double tolerance = piece_tolerance(f), min_size = 1.0 / page.scale;
  const std::string clip = xml_id(id + "-clip", used);
  s += "<g id=\"" + id + "\">\n<clipPath id=\"" + clip + "\"><path d=\"" + d +
       "\"/></clipPath>\n<path fill=\"" + hex_colour(mean_colour(cell.colour)) + "\" d=\"" + d +
       "\"/>\n<g clip-path=\"url(#" + clip + ")\" stroke-width=\"1\" stroke-linejoin=\"round\">\n";
  std::vector<FlatPiece> pieces;
  std::vector<forest::CoonsPatch> scratch;
  for (const forest::CoonsPatch& cp : forest::patch_mesh(cell, scratch)) {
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
}

// The blended estimates painted right after the phong shape shapes[mirror], for its masked
// group (svg_fields.hpp); returns the end of what the group paints. Drawn apart, after the
// group, each estimate's piece was anti-aliased over its mirror's own anti-aliased outline, and
// the page showed through both: in an outline pixel of coverage c, c (1 - c) of the mirror's
// colour against the page's, instead of c (1 - c) of the estimate's change in the group.
template <typename Tiles>
size_t grouped_estimates(const forest::Forest& f, const std::vector<PaintShape>& shapes,
                         size_t mirror, Tiles& tiles, std::set<std::string>& used,
                         std::vector<GroupedEstimate>& out) {
  size_t end = mirror + 1;
  for (; end < shapes.size() && shapes[end].blend && f.is_estimate(shapes[end].node) &&
         f.cell_owner(shapes[end].node) == shapes[mirror].node;
       ++end) {
    GroupedEstimate e;
    e.id = xml_id(f.node_name(shapes[end].node), used);
    const std::vector<GradientTile>& t = tiles.at(end);
    if (!t.empty()) e.tile = t.front();
    e.loops = &shapes[end].loops;
    out.push_back(std::move(e));
  }
  return end;
}

}  // namespace

size_t count_svg_elements(const std::string& text) {
  size_t n = 0;
  for (size_t i = text.find('<'); i != std::string::npos; i = text.find('<', i + 1))
    if (i + 1 < text.size() && text[i + 1] != '/' && text[i + 1] != '!' && text[i + 1] != '?') ++n;
  return n;
}

void draw_svg(ForestSource& source, const DriverOptions& options, OutputFile& out) {
  const forest::Forest& f = source.forest_compact();
  const VectorPage page = vector_page(f, options, {96.0, true, "", 96.0});
  std::string s = svg_head(f, page, options);
  if (options.outlines)
    s += "<g clip-path=\"url(#picture)\" fill=\"none\" stroke=\"#000000\" stroke-width=\"0.35\" "
         "stroke-linejoin=\"round\">\n";
  else
    s += "<g clip-path=\"url(#picture)\" fill-rule=\"nonzero\" stroke=\"none\">\n";

  // Outlines-only previews keep their cubics (they are for looking at the curves).
  const double flatness = options.outlines ? 0.0 : options.svg_flatness;
  const double tol = path_tolerance(f, page, kSvgPathFloor);
  // The painter's plan grouped by level (one <g> per level).
  bool fields = false, over_mirror = false;
  const std::vector<PaintShape> shapes = svg_shapes(f, page, options, fields, over_mirror);
  FieldStats stats;
  size_t elements = 0;  // written so far (count_svg_elements)
  std::set<std::string> used = {"picture", "background"};
  // The phong shapes' tiles, fitted on the worker threads.
  auto is_field = [&](const PaintShape& sh) {
    return fields && !sh.cell && (!sh.flat || sh.blend);
  };
  ShapeBatches<std::vector<GradientTile>> tiles(shapes, options.threads, [&](const PaintShape& sh) {
    if (!is_field(sh)) return std::vector<GradientTile>{};
    if (!sh.blend) return shape_field_tiles(f, page, sh);
    // A blended estimate: its mirror's field over its piece (an output pixel of the build at
    // most) as one linear gradient, blended and shifted to the estimate's mean.
    return opaque_estimate_tiles(f, page, sh);
  });
  for (size_t i = 0; i < shapes.size(); ++i) {
    const PaintShape& shape = shapes[i];
    // One group per paint level (an estimate goes in its mirror's, PaintShape::paint_level).
    const uint32_t level = shape.paint_level;
    if (i == 0 || shapes[i - 1].paint_level != level)
      s += "<g id=\"" + xml_id("level" + std::to_string(level), used) + "\">\n";
    const std::string id = xml_id(f.node_name(shape.node), used);
    if (is_field(shape) && !shape.blend) {
      const std::vector<GradientTile>* own = &tiles.at(i);
      // A copy where estimates follow: their tiles may be the next batch.
      std::vector<GradientTile> kept;
      std::vector<GroupedEstimate> inside;
      size_t end = i + 1;
      if (over_mirror) {
        kept = *own, own = &kept;
        end = grouped_estimates(f, shapes, i, tiles, used, inside);
      }
      append_field_shape(s, page, shape, *own, id, flatness, tol, used, stats, inside);
      i = end - 1;
    } else if (is_field(shape) && shape.blend) {
      append_blended_estimate(s, page, shape, tiles.at(i), id, flatness, tol, used, stats);
    } else if (options.outlines || !shape.cell || shape.cell->colour.is_constant()) {
      s += "<path id=\"" + id + "\"";
      if (!options.outlines) s += " fill=\"" + hex_colour(shape.colour) + "\"";
      s += " d=\"" + path_data(page, shape.loops, flatness, tol) + "\"/>\n";
    } else {
      append_cell_pieces(s, f, page, *shape.cell, id, path_data(page, shape.loops, flatness, tol),
                         used);
    }
    if (i + 1 == shapes.size() || shapes[i + 1].paint_level != level) s += "</g>\n";
    if (s.size() > (1u << 20))
      elements += count_svg_elements(s), out.write(s.data(), s.size()), s.clear();
  }
  s += "</g>\n</svg>\n";
  elements += count_svg_elements(s);
  if (elements > kLibrsvgElementLimit)
    std::fprintf(stderr,
                 "warning: svg: %zu XML elements: librsvg (rsvg-convert, GNOME's viewers) refuses "
                 "files of more than %zu; browsers draw it, and the pdf driver draws the same "
                 "forest\n",
                 elements, kLibrsvgElementLimit);
  if (options.progress && fields)
    std::fprintf(stderr, "svg: %zu gradient tiles, %zu stops\n", stats.tiles, stats.stops);
  out.write(s.data(), s.size());
}

}  // namespace catoptric::drivers
