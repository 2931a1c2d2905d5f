#include "pdf/function_shadings.hpp"

#include <qpdf/Buffer.hh>
#include <qpdf/QPDF.hh>
#include <qpdf/QPDFPageDocumentHelper.hh>
#include <qpdf/QPDFPageObjectHelper.hh>
#include <qpdf/QPDFWriter.hh>

#include <map>
#include <stdexcept>

#include "pdf/ps_field.hpp"

namespace catoptric::drivers {

namespace {

using QOH = QPDFObjectHandle;

// The pattern names the page's content selects with `scn` after `/Pattern cs`, in order.
class PatternFills : public QOH::ParserCallbacks {
 public:
  std::vector<std::string> names;
  void handleObject(QOH obj) override {
    if (obj.isName()) {
      last_name_ = obj.getName();
    } else if (obj.isOperator()) {
      const std::string op = obj.getOperatorValue();
      if (op == "cs") pattern_space_ = last_name_ == "/Pattern";
      if (op == "scn" && pattern_space_) names.push_back(last_name_);
      last_name_.clear();
    }
  }
  void handleEOF() override {}

 private:
  std::string last_name_;
  bool pattern_space_ = false;
};

QOH real(double v) {
  return QOH::newReal(v, 9);
}
QOH reals(std::initializer_list<double> v) {
  std::vector<QOH> items;
  for (double x : v) items.push_back(real(x));
  return QOH::newArray(items);
}

}  // namespace

std::string add_function_shadings(const std::string& cairo_pdf, const forest::Forest& f,
                                  const std::vector<FieldFill>& fills, const VectorPage& page) {
  QPDF pdf;
  pdf.processMemoryFile("pdf driver (Cairo)", cairo_pdf.data(), cairo_pdf.size());
  std::vector<QPDFPageObjectHelper> pages = QPDFPageDocumentHelper(pdf).getAllPages();
  if (pages.size() != 1) throw std::runtime_error("pdf driver: Cairo wrote other than one page");
  PatternFills found;
  pages[0].parseContents(&found);
  if (found.names.size() != fills.size())
    throw std::runtime_error("pdf driver: Cairo's page has " + std::to_string(found.names.size()) +
                             " pattern fills for " + std::to_string(fills.size()) +
                             " phong shapes");
  QOH patterns = pages[0].getAttribute("/Resources", false).getKey("/Pattern");
  // Image plane to the pattern space Cairo's patterns use (its device space, y down).
  const QOH matrix = reals({page.scale, 0, 0, -page.scale_y, page.origin_x, page.origin_y});
  std::map<uint32_t, QOH> functions;  // one program per node
  // The smoothness a viewer may approximate the shading to (a fraction of the colour range):
  // about 1/255, Ghostscript's own floor. Ghostscript paints a function shading as patches of
  // linear colour within the smoothness, and uses its default of 0.02 (5/255, over the bar)
  // unless the pattern's own graphics state says otherwise: a content stream's /SM does not
  // reach a pattern. poppler and MuPDF evaluate the function themselves and ignore it.
  QOH smooth = QOH::newDictionary();
  smooth.replaceKey("/Type", QOH::newName("/ExtGState"));
  smooth.replaceKey("/SM", QOH::newReal(kShadingSmoothness, 4));
  smooth = pdf.makeIndirectObject(smooth);
  for (size_t k = 0; k < fills.size(); ++k) {
    const FieldFill& fill = fills[k];
    const QOH domain = reals({fill.x0, fill.x1, fill.y0, fill.y1});
    auto [fn, fresh] = functions.try_emplace(fill.node);
    if (fresh) {
      fn->second = pdf.newStream(ps_field_program(f, fill.node));
      QOH d = fn->second.getDict();
      d.replaceKey("/FunctionType", QOH::newInteger(4));
      d.replaceKey("/Domain", reals({-1e4, 1e4, -1e4, 1e4}));
      d.replaceKey("/Range", reals({0, 1, 0, 1, 0, 1}));
    }
    QOH shading = QOH::newDictionary();
    shading.replaceKey("/ShadingType", QOH::newInteger(1));
    shading.replaceKey("/ColorSpace", QOH::newName("/DeviceRGB"));
    shading.replaceKey("/Domain", domain);
    shading.replaceKey("/Matrix", matrix);
    shading.replaceKey("/Function", fn->second);
    QOH pattern = patterns.getKey(found.names[k]);
    if (!pattern.isDictionary())
      throw std::runtime_error("pdf driver: pattern " + found.names[k] + " not found");
    pattern.replaceKey("/Shading", pdf.makeIndirectObject(shading));
    pattern.replaceKey("/ExtGState", smooth);
  }
  QPDFWriter w(pdf);
  w.setOutputMemory();
  w.setObjectStreamMode(qpdf_o_generate);
  w.setCompressStreams(true);
  w.write();
  const std::shared_ptr<Buffer> b = w.getBufferSharedPointer();
  return std::string(reinterpret_cast<const char*>(b->getBuffer()), b->getSize());
}

}  // namespace catoptric::drivers
