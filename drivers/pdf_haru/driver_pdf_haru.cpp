#include "pdf_haru/driver_pdf_haru.hpp"

#include <hpdf.h>

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/coons_pieces.hpp"
#include "common/device_path.hpp"
#include "common/field_tiles.hpp"
#include "common/paint_plan.hpp"
#include "common/vector_page.hpp"
#include "forest/mesh_tree.hpp"

namespace catoptric::drivers {

namespace {

using forest::Colour;
using forest::Point;

double clamp01(double v) {
  return v > 0 ? (v < 1 ? v : 1) : 0;
}

// libharu reports errors through a callback; remember the first and fail after the call.
struct HaruErrors {
  HPDF_STATUS error = HPDF_OK, detail = 0;
};

void on_error(HPDF_STATUS error, HPDF_STATUS detail, void* user) {
  auto* e = static_cast<HaruErrors*>(user);
  if (e->error == HPDF_OK) e->error = error, e->detail = detail;
}

void check(const HaruErrors& e, const char* what) {
  if (e.error == HPDF_OK) return;
  char buf[96];
  std::snprintf(buf, sizeof buf, "error 0x%04X, detail %u", unsigned(e.error), unsigned(e.detail));
  throw std::runtime_error(std::string("pdf-haru driver: ") + what + ": " + buf);
}

void fill_colour(HPDF_Page page, const Colour& c) {
  HPDF_Page_SetRGBFill(page, HPDF_REAL(clamp01(c.r)), HPDF_REAL(clamp01(c.g)),
                       HPDF_REAL(clamp01(c.b)));
}

// libharu writes points to 1/10 000 pt; paths are simplified by no less than 1/100.
constexpr double kPathFloor = 0.01;  // pt

// A loop as the device sees it (common/device_path.hpp), within `tol` pt; a line that closes it
// is implied by the close.
void add_beziers(HPDF_Page page, const VectorPage& vp, double tol, const forest::Bezier* b,
                 size_t n) {
  if (n == 0) return;
  const DeviceLoop loop = device_loop(vp, b, n, tol);
  HPDF_Page_MoveTo(page, HPDF_REAL(loop.start.x), HPDF_REAL(loop.start.y));
  for (size_t i = 0; i < loop.segments.size(); ++i) {
    const DeviceSegment& s = loop.segments[i];
    if (!s.line)
      HPDF_Page_CurveTo(page, HPDF_REAL(s.c1.x), HPDF_REAL(s.c1.y), HPDF_REAL(s.c2.x),
                        HPDF_REAL(s.c2.y), HPDF_REAL(s.end.x), HPDF_REAL(s.end.y));
    else if (i + 1 < loop.segments.size())
      HPDF_Page_LineTo(page, HPDF_REAL(s.end.x), HPDF_REAL(s.end.y));
  }
  HPDF_Page_ClosePath(page);
}

void add_loops(HPDF_Page page, const VectorPage& vp, double tol,
               const std::vector<std::vector<forest::Bezier>>& loops) {
  for (const std::vector<forest::Bezier>& loop : loops)
    add_beziers(page, vp, tol, loop.data(), loop.size());
}

// A phong shape of the painter's plan: its field as flat tiles (field_tiles.hpp) clipped to
// the shape, each grown by half a unit so that its edges lie on its neighbours' colours.
size_t fill_field(HPDF_Page page, const VectorPage& vp, double tol,
                  const std::vector<GradientTile>& tiles, const PaintShape& shape) {
  constexpr double kOverlap = 0;
  HPDF_Page_GSave(page);
  add_loops(page, vp, tol, shape.loops);
  HPDF_Page_Clip(page);
  HPDF_Page_EndPath(page);
  for (const GradientTile& t : tiles) {
    fill_colour(page, t.stops.front().colour);
    // The tiles are in a y-down frame (field_tiles.hpp); the page's y runs up.
    HPDF_Page_Rectangle(page, HPDF_REAL(t.x0 - kOverlap), HPDF_REAL(vp.page_h - t.y1 - kOverlap),
                        HPDF_REAL(t.x1 - t.x0 + 2 * kOverlap), HPDF_REAL(t.y1 - t.y0 + 2 * kOverlap));
    HPDF_Page_Fill(page);
  }
  HPDF_Page_GRestore(page);
  return tiles.size();
}

// The blend modes of the limb estimates (forest/estimate_blend.hpp), one graphics state each,
// made when first needed.
struct BlendModes {
  HPDF_Doc pdf;
  HPDF_ExtGState state[3] = {nullptr, nullptr, nullptr};  // normal, multiply, screen
  void set(HPDF_Page page, int k) {
    if (!state[k]) {
      state[k] = HPDF_CreateExtGState(pdf);
      const HPDF_BlendMode mode[3] = {HPDF_BM_NORMAL, HPDF_BM_MULTIPLY, HPDF_BM_SCREEN};
      HPDF_ExtGState_SetBlendMode(state[k], mode[k]);
    }
    HPDF_Page_SetExtGState(page, state[k]);
  }
};

// A limb estimate over its mirror's field: its shape filled in multiply and/or screen mode.
void fill_blended(HPDF_Page page, const VectorPage& vp, double tol, const PaintShape& shape,
                  BlendModes& modes) {
  const forest::EstimateBlend& b = shape.blend_fills;
  for (int k = 1; k <= 2; ++k) {
    if (!(k == 1 ? b.multiply : b.screen)) continue;
    modes.set(page, k);
    fill_colour(page, k == 1 ? b.multiply_by : b.screen_with);
    add_loops(page, vp, tol, shape.loops);
    HPDF_Page_Fill(page);
  }
  if (b.multiply || b.screen) modes.set(page, 0);
}

// An opaque limb estimate (opaque_estimate_tiles): the shape filled in each tile's colour
// through the tile's square as the clip. The squares lie on the device's whole-unit grid, so a
// viewer clips at pixel edges exactly, and the shape's own edge is the fill's, anti-aliased
// once. (Clipped the other way, to the shape, MuPDF takes a clip path that is a rectangle, as
// most estimate pieces are, for its pixel box rounded outwards, and a tile's square filled
// through it painted a whole pixel beyond a piece 0.01 px off the grid.) A tile that holds the
// whole shape needs no clip.
size_t fill_opaque(HPDF_Page page, const VectorPage& vp, double tol,
                   const std::vector<GradientTile>& tiles, const PaintShape& shape) {
  const auto [x0, y0, x1, y1] = tile_frame_box(vp, shape);  // y down, as the tiles
  for (const GradientTile& t : tiles) {
    // A piece within a hundredth of a unit of one tile (opaque_estimate_tiles left out the
    // tiles of such slivers) is filled whole.
    constexpr double kSliver = 0.02;
    const bool whole = tiles.size() == 1 && t.x0 - kSliver <= x0 && x1 <= t.x1 + kSliver &&
                       t.y0 - kSliver <= y0 && y1 <= t.y1 + kSliver;
    if (!whole) {
      HPDF_Page_GSave(page);
      HPDF_Page_Rectangle(page, HPDF_REAL(t.x0), HPDF_REAL(vp.page_h - t.y1),
                          HPDF_REAL(t.x1 - t.x0), HPDF_REAL(t.y1 - t.y0));
      HPDF_Page_Clip(page);
      HPDF_Page_EndPath(page);
    }
    fill_colour(page, t.stops.front().colour);
    add_loops(page, vp, tol, shape.loops);
    HPDF_Page_Fill(page);
    if (!whole) HPDF_Page_GRestore(page);
  }
  return tiles.size();
}

// The painter's plan (common/paint_plan.hpp): whole regions in order, each boundary
// anti-aliased once. Returns the flat tiles painted.
size_t paint_shapes(HPDF_Doc pdf, HPDF_Page page, const VectorPage& vp, double tol,
                    const forest::Forest& f, const DriverOptions& options) {
  size_t tiles = 0;
  std::vector<FlatPiece> pieces;
  std::vector<forest::CoonsPatch> scratch;  // a compact cell's mesh
  // Phong pieces: within piece_tolerance, or one device unit across (docs/drivers.md).
  const double tolerance = piece_tolerance(f), min_size = 1.0 / vp.scale;
  // Blended estimates: where they are device pixels, opaque flat tiles of their mirror's field
  // (opaque_estimate_tiles), laid out as shapes of their own, so their mirror's edge is not
  // painted under theirs; elsewhere blend modes over their mirror (estimates_over_mirror).
  const PaintPlan plan = paint_plan(
      f, f.shading.has_value(),
      options.flat_estimates ? EstimatePaint::kFlat : EstimatePaint::kOpaque, 1 / vp.scale);
  if (options.progress) report_plan(plan);
  TileOptions flat;
  flat.max_stops = 1, flat.tolerance = tolerance, flat.min_size = 1;
  BlendModes blend_modes{pdf};
  for (const PaintShape& shape : plan.shapes) {
    if (plan.phong && !shape.cell && !shape.flat) {
      tiles += fill_field(page, vp, tol, shape_field_tiles(f, vp, shape, flat), shape);
      continue;
    }
    if (shape.blend && plan.estimates_over_mirror) {
      fill_blended(page, vp, tol, shape, blend_modes);
      continue;
    }
    if (shape.blend) {
      tiles += fill_opaque(page, vp, tol, opaque_estimate_tiles(f, vp, shape, &flat), shape);
      continue;
    }
    const bool field = shape.cell && !shape.cell->colour.is_constant();
    fill_colour(page, field ? mean_colour(shape.cell->colour) : shape.colour);
    add_loops(page, vp, tol, shape.loops);
    HPDF_Page_Fill(page);
    if (!field) continue;
    // The pieces, clipped to the patch and each also stroked 1 pt wide in its own colour:
    // viewers anti-alias each piece alone and leave seams where pieces abut (conflation);
    // the stroke covers them with a colour within the tolerance of the neighbour's.
    HPDF_Page_GSave(page);
    add_loops(page, vp, tol, shape.loops);
    HPDF_Page_Clip(page);
    HPDF_Page_EndPath(page);
    HPDF_Page_SetLineWidth(page, 1);
    HPDF_Page_SetLineJoin(page, HPDF_ROUND_JOIN);
    for (const forest::CoonsPatch& cp : forest::patch_mesh(*shape.cell, scratch)) {
      pieces.clear();
      coons_flat_pieces(cp, tolerance, pieces, min_size);
      for (const FlatPiece& piece : pieces) {
        fill_colour(page, piece.colour);
        HPDF_Page_SetRGBStroke(page, HPDF_REAL(clamp01(piece.colour.r)),
                               HPDF_REAL(clamp01(piece.colour.g)),
                               HPDF_REAL(clamp01(piece.colour.b)));
        add_beziers(page, vp, tol, piece.edges, 4);
        HPDF_Page_FillStroke(page);
      }
    }
    HPDF_Page_GRestore(page);
  }
  return tiles;
}

}  // namespace

void draw_pdf_haru(ForestSource& source, const DriverOptions& options, OutputFile& out) {
  const forest::Forest& f = source.forest_compact();
  const VectorPage vp = vector_page(f, options, {72.0, false, "", 72.0});
  const double tol = path_tolerance(f, vp, kPathFloor);
  HaruErrors errors;
  std::unique_ptr<std::remove_pointer_t<HPDF_Doc>, void (*)(HPDF_Doc)> doc(
      HPDF_New(on_error, &errors), HPDF_Free);
  if (!doc) throw std::runtime_error("pdf-haru driver: cannot create a document");
  HPDF_Doc pdf = doc.get();
  HPDF_SetCompressionMode(pdf, HPDF_COMP_ALL);
  HPDF_SetInfoAttr(pdf, HPDF_INFO_CREATOR, "catoptric");
  HPDF_Page page = HPDF_AddPage(pdf);
  check(errors, "adding a page");
  HPDF_Page_SetWidth(page, HPDF_REAL(vp.page_w));
  HPDF_Page_SetHeight(page, HPDF_REAL(vp.page_h));
  // The background fills the whole page, as the raster drivers fill their whole device; the
  // picture is clipped to its rectangle. (Colours are set outside path construction, as PDF
  // requires.)
  fill_colour(page, options.outlines ? Colour{1, 1, 1} : f.background);
  HPDF_Page_Rectangle(page, 0, 0, HPDF_REAL(vp.page_w), HPDF_REAL(vp.page_h));
  HPDF_Page_Fill(page);
  HPDF_Page_Rectangle(page, HPDF_REAL(vp.pic_x0), HPDF_REAL(vp.pic_y0),
                      HPDF_REAL(vp.pic_x1 - vp.pic_x0), HPDF_REAL(vp.pic_y1 - vp.pic_y0));
  HPDF_Page_Clip(page);
  HPDF_Page_EndPath(page);  // "W n": the clip takes effect
  size_t tiles = 0;
  if (options.outlines) {
    HPDF_Page_SetLineWidth(page, 0.25);
    HPDF_Page_SetLineJoin(page, HPDF_ROUND_JOIN);
    HPDF_Page_SetRGBStroke(page, 0, 0, 0);
    for (const forest::Patch& patch : f.subdivision) {
      for (const forest::Loop& l : patch.boundary)
        add_beziers(page, vp, tol, l.segments.data(), l.segments.size());
      HPDF_Page_Stroke(page);
    }
  } else {
    tiles = paint_shapes(pdf, page, vp, tol, f, options);
  }
  check(errors, "drawing");
  if (options.progress && tiles > 0) std::fprintf(stderr, "pdf-haru: %zu flat tiles\n", tiles);
  HPDF_SaveToStream(pdf);
  check(errors, "writing");
  std::vector<HPDF_BYTE> buf(1 << 16);
  for (;;) {
    HPDF_UINT32 n = HPDF_UINT32(buf.size());
    const HPDF_STATUS st = HPDF_ReadFromStream(pdf, buf.data(), &n);
    if (n > 0) out.write(buf.data(), n);
    if (st == HPDF_STREAM_EOF) break;
    if (st != HPDF_OK) throw std::runtime_error("pdf-haru driver: reading the document stream");
  }
}

}  // namespace catoptric::drivers
