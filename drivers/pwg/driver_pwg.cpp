#include "pwg/driver_pwg.hpp"

#include <cups/raster.h>
#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <vector>

#include "core/error.hpp"

namespace catoptric::drivers {

namespace {

// libcups, loaded when a PWG file is first written rather than with the program: it brings
// gnutls, krb5, avahi and dbus, about 4 ms of every catoptric process's start (24% of
// `catoptric --version`) for the one driver that uses it.
struct Cups {
  decltype(&cupsRasterInitPWGHeader) init_pwg_header;
  decltype(&cupsRasterOpenIO) open_io;
  decltype(&cupsRasterWriteHeader2) write_header2;
  decltype(&cupsRasterWritePixels) write_pixels;
  decltype(&cupsRasterClose) close;
  decltype(&cupsRasterErrorString) error_string;
  decltype(&pwgMediaForSize) media_for_size;
};

template <class F>
void resolve(void* lib, const char* name, F& f) {
  f = reinterpret_cast<F>(dlsym(lib, name));
  if (!f) throw std::runtime_error(std::string("pwg driver: libcups has no ") + name);
}

const Cups& cups() {
  static const Cups api = [] {
    void* lib = dlopen("libcups.so.2", RTLD_NOW | RTLD_LOCAL);
    if (!lib)
      throw std::runtime_error(std::string("pwg driver: cannot load libcups (") + dlerror() +
                               "); it comes with the libcups2 package");
    Cups c;
    resolve(lib, "cupsRasterInitPWGHeader", c.init_pwg_header);
    resolve(lib, "cupsRasterOpenIO", c.open_io);
    resolve(lib, "cupsRasterWriteHeader2", c.write_header2);
    resolve(lib, "cupsRasterWritePixels", c.write_pixels);
    resolve(lib, "cupsRasterClose", c.close);
    resolve(lib, "cupsRasterErrorString", c.error_string);
    resolve(lib, "pwgMediaForSize", c.media_for_size);
    return c;
  }();
  return api;
}

class PwgWriter : public SplitRowWriter {
 public:
  PwgWriter(const PageGeometry& page, const DriverOptions& options, OutputFile& out)
      : out_(out), w_(page.width_px), depth_(options.bit_depth) {
    cups_page_header2_t h;
    const int dpi = int(std::lround(page.dpi));
    pwg_media_t* media = media_for(page, options);
    if (!media || !cups().init_pwg_header(&h, media, depth_ == 16 ? "srgb_16" : "srgb_8", dpi, dpi,
                                           "one-sided", nullptr))
      fail("cupsRasterInitPWGHeader");
    // The raster is the page geometry's, which libcups would recompute from the media size
    // with truncation; the image box is written from the float box in points, so round that
    // up by half a pixel to land on whole pixels.
    h.cupsWidth = unsigned(w_), h.cupsHeight = unsigned(page.height_px);
    h.cupsBytesPerLine = unsigned(w_ * 3 * depth_ / 8);
    h.cupsInteger[CUPS_RASTER_PWG_TotalPageCount] = 1;
    // The media's size in points, rounded (libcups truncates: A4 would be 841 pt tall, not the
    // 842 of its PPD size and of this driver before libcups).
    h.PageSize[0] = unsigned(std::lround(72.0 * media->width / 2540));
    h.PageSize[1] = unsigned(std::lround(72.0 * media->length / 2540));
    h.cupsImagingBBox[2] = float((w_ + 0.5) * 72.0 / page.dpi);
    h.cupsImagingBBox[3] = float((page.height_px + 0.5) * 72.0 / page.dpi);
    // PWG 5102.4 reserves the octets of CUPS' ImagingBoundingBox (the ImageBox integers above
    // replace it); cupsRasterInitPWGHeader fills them with the page size, so zero them again.
    std::fill(std::begin(h.ImagingBoundingBox), std::end(h.ImagingBoundingBox), 0u);
    raster_ = cups().open_io(write_out, this, CUPS_RASTER_WRITE_PWG);
    if (!raster_) fail("cupsRasterOpenIO");
    if (!cups().write_header2(raster_, &h)) fail("cupsRasterWriteHeader2");
  }
  ~PwgWriter() override {
    if (raster_) cups().close(raster_);
  }

  void encode(int, int count, const double* rgb, std::vector<unsigned char>& bytes) const override {
    quantise_row(rgb, size_t(count) * w_ * 3, depth_, bytes);
    // libcups takes 16-bit samples in host order and writes them big-endian.
    if (depth_ == 16)
      for (size_t k = 0; k + 1 < bytes.size(); k += 2) {
        const uint16_t v = uint16_t(bytes[k] << 8 | bytes[k + 1]);
        std::memcpy(&bytes[k], &v, 2);
      }
  }
  void write_encoded(int, int count, const std::vector<unsigned char>& bytes) override {
    const size_t row_bytes = bytes.size() / size_t(std::max(count, 1));
    for (int r = 0; r < count; ++r)
      if (cups().write_pixels(raster_,
                                const_cast<unsigned char*>(bytes.data() + size_t(r) * row_bytes),
                                unsigned(row_bytes)) != row_bytes)
        fail("cupsRasterWritePixels");
  }
  void finish() override {
    cups().close(raster_);  // flushes nothing: the last line went out with the last row
    raster_ = nullptr;
    if (error_) std::rethrow_exception(error_);
  }

 private:
  // The media named by --page (its real size, so that the name is found at any dpi), else the
  // raster's own size; libcups gives a standard name when the size is one, else a custom one.
  static pwg_media_t* media_for(const PageGeometry& page, const DriverOptions& options) {
    double w_in = page.width_in(), h_in = page.height_in();
    if (!options.page.empty()) parse_page_size(options.page, w_in, h_in);
    return cups().media_for_size(int(std::lround(w_in * 2540)), int(std::lround(h_in * 2540)));
  }
  // libcups' output callback: writes through the OutputFile, keeping its error for fail().
  static ssize_t write_out(void* ctx, unsigned char* data, size_t bytes) {
    auto* self = static_cast<PwgWriter*>(ctx);
    try {
      self->out_.write(data, bytes);
      return ssize_t(bytes);
    } catch (...) {
      self->error_ = std::current_exception();
      return -1;
    }
  }
  [[noreturn]] void fail(const char* call) {
    if (error_) std::rethrow_exception(error_);
    throw std::runtime_error(out_.path() + ": " + call + ": " + cups().error_string());
  }

  OutputFile& out_;
  int w_, depth_;
  cups_raster_t* raster_ = nullptr;
  std::exception_ptr error_;
};

std::unique_ptr<RowWriter> open_pwg(const PageGeometry& page, const DriverOptions& options,
                                    OutputFile& out) {
  check_bit_depth(options, "pwg");
  if (std::lround(page.dpi) < 1)
    throw InputError("--dpi: the pwg driver writes whole dots per inch, at least 1");
  return std::make_unique<PwgWriter>(page, options, out);
}

}  // namespace

const RasterFormat kPwgFormat = {300, open_pwg};

void draw_pwg(ForestSource& source, const DriverOptions& options, OutputFile& out) {
  draw_raster(kPwgFormat, source, options, out);
}

}  // namespace catoptric::drivers
