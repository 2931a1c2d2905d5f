// The driver interface. A driver turns a forest into one output file; it sees only the forest
// and its options (never global state). The call protocol is written out in prose in
// docs/driver-writers.md; in short:
//
//   1. The front end (cli/) picks a DriverInfo from the registry
//      (drivers/registry/driver_registry.cpp) by --driver or by the output's extension, and
//      fills DriverOptions from the command line.
//   2. It opens the output (OutputFile: a temporary renamed into place on success, or stdout)
//      and calls info.draw(source, options, out) once.
//   3. draw() reads the header, computes the page (common/page_geometry.hpp), then emits
//      the picture: vector drivers walk source.forest() patches; streaming raster drivers ask
//      the source for the patches of one band of rows at a time.
//   4. draw() returns normally only when everything was written; the front end then commits
//      the file. On any error it throws (InputError for bad options) and the file vanishes.
//
// Raster drivers also have a row-stream entry (DriverInfo::raster, common/raster_driver.hpp)
// that `render` uses for the methods that produce rows instead of a forest.
#pragma once

#include <string>
#include <vector>

#include "forest/forest.hpp"
#include "forest/forest_source.hpp"
#include "io/output_file.hpp"

namespace catoptric::drivers {

struct RasterFormat;  // common/raster_driver.hpp

// Drivers read forests through this interface (src/forest/forest_source.hpp).
using forest::ForestSource;

enum Capability : unsigned {
  kVector = 1u << 0,     // resolution-independent output
  kCurves = 1u << 1,     // native cubic Beziers (otherwise curves are flattened)
  kFills = 1u << 2,      // filled regions
  kPens = 1u << 3,       // strokes with numbered pens (plotters)
  kRaster = 1u << 4,     // pixels
  kStreaming = 1u << 5,  // band by band, bounded memory, each pixel written once
  kColourMesh = 1u << 6, // phong colour fields as native smooth shading
};

// Where the picture goes on the device. Exactly one of size or page is set by the user;
// drivers get both resolved by page_geometry.
struct DriverOptions {
  int width_px = 0, height_px = 0;  // --size WxH (0: derived from page and dpi, or the forest)
  std::string page;                 // --page: "a4", "letter", "210x297mm", "8.5x11in", ""
  double dpi = 0;                   // --dpi (0: driver's default)
  double margin_mm = 0;             // --margin
  bool fit = true;                  // scale the picture to fit the page (else 1 px = 1/dpi in)
  bool outlines = false;            // outlines-only preview (PDF, SVG)
  // SVG: curves written as lines within this many device units of the cubics (0: as cubics).
  // Chromium flattens a cubic itself only to about 1/8 px, always inside a convex curve
  // (docs/drivers.md, "What the viewers show").
  double svg_flatness = 1.0 / 16;
  // pdf: device units where a phong field changes by more than 6/255 are also painted flat in
  // their mean over the function shading. Closer at the drawn size in viewers that point-sample
  // a shading (poppler, MuPDF); blocky where the page is zoomed or printed finer (docs/drivers.md,
  // "pdf, fast cells").
  bool pdf_fast_cells = false;
  // Paint limb estimates (docs/ctm.md) in their one measured colour instead of blended over
  // their mirror's shading (forest/estimate_blend.hpp): the same at the build's size, squares
  // where the page is drawn, zoomed or printed finer (docs/drivers.md, "Limb estimates in vector
  // files").
  bool flat_estimates = false;
  int bit_depth = 8;                // raster drivers
  bool hpgl2 = false;               // HP-GL/2 (PE, BZ) instead of HP-GL/1
  bool hatch = false;               // HP-GL hatch fills
  std::string pnm_kind;             // "pbm", "pgm", "ppm" ("" = by extension, else ppm)
  int threads = 0;                  // 0: all cores
  bool progress = false;            // progress line on stderr
};

// The options of DriverOptions that only some drivers read (DriverInfo::reads): the command line
// warns when one is given to a driver that does not read it.
enum DriverOptionUse : unsigned {
  kReadsOutlines = 1u << 0,
  kReadsSvgFlatness = 1u << 1,
  kReadsPdfFastCells = 1u << 2,
  kReadsFlatEstimates = 1u << 3,
  kReadsHpgl2 = 1u << 4,
  kReadsHatch = 1u << 5,
  kReadsPnmKind = 1u << 6,
};

struct DriverInfo {
  const char* name;         // --driver NAME
  const char* extensions;   // space-separated, lower case: "pdf", "hpgl plt"
  unsigned capabilities;    // Capability flags
  const char* summary;      // one line for `catoptric drivers`
  void (*draw)(ForestSource& source, const DriverOptions& options, OutputFile& out);
  const RasterFormat* raster = nullptr;  // raster drivers: rows in, the same file out
  unsigned reads = 0;                    // DriverOptionUse flags
};

}  // namespace catoptric::drivers
