// The viewers people open our PDF and SVG files in, run as a user would: poppler (pdftoppm),
// MuPDF (mutool draw), Ghostscript (gs) for PDF, librsvg (rsvg-convert) and headless Chromium for
// SVG, each asked for a W x H pixel picture of a W x H page, and the measures the vector tests
// compare them with the png driver by (docs/drivers.md, "What the viewers show").
#pragma once

#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <mutex>

#include "raster/pixel_render.hpp"
#include "raster/png_read.hpp"
#include "test_support.hpp"

namespace catoptric::test {

enum class Viewer { kPoppler, kMupdf, kGhostscript, kRsvg, kChromium };

inline constexpr Viewer kPdfViewers[] = {Viewer::kPoppler, Viewer::kMupdf, Viewer::kGhostscript};
inline constexpr Viewer kSvgViewers[] = {Viewer::kRsvg, Viewer::kChromium};

struct ViewDiff {
  double mean = 0;     // mean absolute difference, per channel, in [0, 1]
  double over16 = 0;   // share of pixels with a channel more than 16/255 off
  double within4 = 0;  // share of pixels with every channel within 4/255
  double worst = 0;    // the largest difference of a channel
  bool meets_bar() const {
    return mean <= 1.0 / 255 && within4 >= 0.99;
  }  // image_compare.hpp's bar
};

namespace detail {

// Chromium as the probe of this machine runs it (no sandbox as root, no network, a fresh
// profile), screenshotting a page that shows the SVG at its size with no margin or scrollbar.
inline std::string chromium_command(const std::string& svg, const std::string& png, int w, int h,
                                    const std::string& dir) {
  const std::string html = dir + "/page.html";
  write_file(html,
             "<!DOCTYPE html><html><head><style>html,body{margin:0;padding:0;overflow:hidden}"
             "img{display:block}</style></head><body><img src=\"file://" +
                 svg + "\" width=\"" + std::to_string(w) + "\" height=\"" + std::to_string(h) +
                 "\"></body></html>");
  return "chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
         "--disable-background-networking --disable-component-update --disable-sync "
         "--hide-scrollbars "
         "--force-device-scale-factor=1 --force-color-profile=srgb --user-data-dir='" +
         dir + "/profile' --screenshot='" + png + "' --window-size=" + std::to_string(w) + "," +
         std::to_string(h) + " 'file://" + html + "'";
}

inline std::string absolute(const std::string& path) {
  if (!path.empty() && path[0] == '/') return path;
  char buf[4096];
  return std::string(getcwd(buf, sizeof buf) ? buf : ".") + "/" + path;
}

}  // namespace detail

inline const char* viewer_name(Viewer v) {
  switch (v) {
    case Viewer::kPoppler:
      return "poppler";
    case Viewer::kMupdf:
      return "MuPDF";
    case Viewer::kGhostscript:
      return "Ghostscript";
    case Viewer::kRsvg:
      return "rsvg-convert";
    case Viewer::kChromium:
      return "Chromium";
  }
  return "?";
}

// "" when the viewer runs here, else what is missing.
inline std::string viewer_missing(Viewer v) {
  static std::mutex m;
  static std::map<Viewer, std::string> known;
  std::lock_guard<std::mutex> lock(m);
  auto it = known.find(v);
  if (it != known.end()) return it->second;
  const char* probe = v == Viewer::kPoppler       ? "pdftoppm -v"
                      : v == Viewer::kMupdf       ? "mutool -v"
                      : v == Viewer::kGhostscript ? "gs --version"
                      : v == Viewer::kRsvg        ? "rsvg-convert --version"
                                                  : "chromium --version";
  const RunResult r = run_shell(probe);
  std::string why;
  if (r.exit_code != 0)
    why = std::string(viewer_name(v)) + " cannot run here (`" + probe + "` exits " +
          std::to_string(r.exit_code) + "; scripts/setup-deps.sh installs it)";
  return known[v] = why;
}

// Skips the test with that message, or fails it when CI=true (CI installs every viewer).
inline void require_viewer(Viewer v) {
  const std::string why = viewer_missing(v);
  if (why.empty()) return;
  const char* ci = std::getenv("CI");
  if (ci && std::string(ci) == "true") FAIL() << why << " (CI=true: every viewer must run)";
  GTEST_SKIP() << why;
}

// The viewer's picture of `file` (a W x H page: pt for PDF, px for SVG) at W x H pixels, read
// back as linear values in [0, 1]. Fails the test (and returns an empty image) on error.
inline Image view(Viewer v, const std::string& file, int w, int h, const std::string& dir) {
  const std::string png = detail::absolute(dir) + "/view-" + viewer_name(v) + ".png",
                    in = detail::absolute(file);
  std::string cmd;
  switch (v) {
    case Viewer::kPoppler:
      cmd = "pdftoppm -png -r 72 -singlefile '" + in + "' '" + png.substr(0, png.size() - 4) + "'";
      break;
    case Viewer::kMupdf:
      cmd = "mutool draw -q -r 72 -o '" + png + "' '" + in + "'";
      break;
    case Viewer::kGhostscript:
      cmd =
          "gs -q -dNOPAUSE -dBATCH -dSAFER -sDEVICE=png16m -r72 -dGraphicsAlphaBits=4 "
          "-dTextAlphaBits=4 "
          "-sOutputFile='" +
          png + "' '" + in + "'";
      break;
    case Viewer::kRsvg:
      cmd = "rsvg-convert -w " + std::to_string(w) + " -h " + std::to_string(h) + " -o '" + png +
            "' '" + in + "'";
      break;
    case Viewer::kChromium:
      cmd = detail::chromium_command(in, png, w, h, detail::absolute(dir));
      break;
  }
  std::remove(png.c_str());
  const RunResult r = run_shell(cmd);
  if (r.exit_code != 0 || !file_exists(png)) {
    ADD_FAILURE() << viewer_name(v) << " failed on " << file << " (exit " << r.exit_code
                  << "): " << r.err;
    return {};
  }
  Image img = read_png(png);
  std::remove(png.c_str());
  if (img.width != w || img.height != h) {
    ADD_FAILURE() << viewer_name(v) << " drew " << file << " at " << img.width << "x" << img.height
                  << ", not " << w << "x" << h;
    return {};
  }
  return img;
}

inline ViewDiff view_diff(const Image& a, const Image& b) {
  ViewDiff d;
  if (a.width != b.width || a.height != b.height || a.rgb.empty()) {
    ADD_FAILURE() << "pictures of different sizes";
    d.mean = d.over16 = 1;
    return d;
  }
  const size_t n = size_t(a.width) * a.height;
  double sum = 0;
  size_t over = 0, within = 0;
  for (size_t p = 0; p < n; ++p) {
    double worst = 0;
    for (int c = 0; c < 3; ++c) {
      const double e =
          std::abs(std::clamp(a.rgb[3 * p + c], 0.0, 1.0) - std::clamp(b.rgb[3 * p + c], 0.0, 1.0));
      sum += e, worst = std::max(worst, e);
    }
    over += worst > 16.0 / 255 + 1e-9;
    within += worst <= 4.0 / 255 + 1e-9;
    d.worst = std::max(d.worst, worst);
  }
  d.mean = sum / (3.0 * double(n));
  d.over16 = double(over) / double(n);
  d.within4 = double(within) / double(n);
  return d;
}

}  // namespace catoptric::test
