// The one table of drivers: name, extensions, capabilities, summary, entry points. To add a driver,
// write drivers/<name>/driver_<name>.{hpp,cpp} and add its row here (docs/driver-writers.md).
#include <sstream>

#include "registry/driver_registry.hpp"
#include "hpgl/driver_hpgl.hpp"
#include "pdf/driver_pdf.hpp"
#include "pdf_haru/driver_pdf_haru.hpp"
#include "svg/driver_svg.hpp"
#include "io/output_file.hpp"
#include "png/driver_png.hpp"
#include "pnm/driver_pnm.hpp"
#include "pwg/driver_pwg.hpp"

namespace catoptric::drivers {

const std::vector<DriverInfo>& driver_registry() {
  static const std::vector<DriverInfo> table = {
      {"png", "png", kRaster | kStreaming | kFills,
       "PNG, exact area-coverage anti-aliasing, 8/16-bit RGB, banded", draw_png, &kPngFormat,
       kReadsFlatEstimates},
      {"pnm", "ppm pgm pbm pnm", kRaster | kStreaming | kFills,
       "Netpbm P4/P5/P6 (pbm, pgm, ppm), 8/16-bit, banded", draw_pnm, &kPnmFormat,
       kReadsFlatEstimates | kReadsPnmKind},
      {"pwg", "pwg", kRaster | kStreaming | kFills,
       "PWG Raster (IPP Everywhere / CUPS), sRGB 8/16-bit, 300 dpi default", draw_pwg, &kPwgFormat,
       kReadsFlatEstimates},
      {"pdf", "pdf", kVector | kCurves | kFills | kColourMesh,
       "PDF via Cairo: exact curves, flat fills, phong fields as exact function shadings",
       draw_pdf_cairo, nullptr, kReadsOutlines | kReadsPdfFastCells | kReadsFlatEstimates},
      {"pdf-haru", "pdf", kVector | kCurves | kFills,
       "lean compressed PDF via libharu: exact curves, flat fills (phong as flat pieces)",
       draw_pdf_haru, nullptr, kReadsOutlines | kReadsFlatEstimates},
      {"svg", "svg", kVector | kCurves | kFills,
       "SVG text: exact curves, flat fills, one group per reflection level, ids per node", draw_svg,
       nullptr, kReadsOutlines | kReadsSvgFlatness | kReadsFlatEstimates},
      {"hpgl", "hpgl plt hgl", kVector | kPens,
       "HP-GL plotter outlines, hidden lines removed, one pen per level (HP-GL/2, hatch opt.)",
       draw_hpgl, nullptr, kReadsOutlines | kReadsHpgl2 | kReadsHatch},
  };
  return table;
}

const DriverInfo* find_driver(const std::string& name) {
  for (const DriverInfo& d : driver_registry())
    if (name == d.name) return &d;
  return nullptr;
}

const DriverInfo* driver_for_path(const std::string& path) {
  const std::string ext = file_extension(path);
  if (ext.empty()) return nullptr;
  for (const DriverInfo& d : driver_registry()) {
    std::istringstream exts(d.extensions);
    for (std::string e; exts >> e;)
      if (e == ext) return &d;  // the first row with the extension is its default driver
  }
  return nullptr;
}

}  // namespace catoptric::drivers
