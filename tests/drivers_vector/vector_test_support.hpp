// Helpers for the vector driver tests: run a driver on an in-memory forest
// (MemoryForestSource), read PNGs written by third-party rasterisers (pdftoppm, rsvg-convert,
// hp2xx) through netpbm, and the reference raster from the exact area-coverage rasteriser
// (src/raster/coverage_raster.hpp).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "registry/driver_registry.hpp"
#include "forest/forest.hpp"
#include "forest/memory_forest_source.hpp"
#include "io/output_file.hpp"
#include "raster/coverage_raster.hpp"
#include "fixtures/forest_fixtures.hpp"
#include "test_support.hpp"

namespace catoptric::test {

// The fixture forests every vector driver test draws, with the device size for each.
struct Case {
  const char* name;
  forest::Forest (*make)();
  int width, height;
};

// Distance from p to the segment a -> b (to a when they coincide).
inline double distance_to_segment(forest::Point p, forest::Point a, forest::Point b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  return std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
}

inline forest::Forest many64() { return fixtures::fixture_many(64); }

inline const Case kCases[] = {{"discs", fixtures::fixture_discs, 320, 240},
                              {"phong", fixtures::fixture_phong, 250, 250},
                              {"many", many64, 512, 384}};

struct Image {
  int width = 0, height = 0, channels = 0;  // 1 (grey) or 3 (RGB)
  std::vector<unsigned char> data;
  double value(int x, int y, int c) const {
    return data[(size_t(y) * width + x) * channels + (channels == 1 ? 0 : c)] / 255.0;
  }
};

inline void run_driver(const std::string& name, const forest::Forest& f,
                       const drivers::DriverOptions& options, const std::string& path) {
  const drivers::DriverInfo* info = drivers::find_driver(name);
  ASSERT_NE(info, nullptr) << name;
  forest::MemoryForestSource source(f);
  OutputFile out(path);
  info->draw(source, options, out);
  out.commit();
}

inline Image read_image(const std::string& path) {
  std::string bytes;
  if (path.size() > 4 && path.compare(path.size() - 4, 4, ".png") == 0) {
    const RunResult r = run_shell("pngtopnm '" + path + "'");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    bytes = r.out;
  } else {
    bytes = read_file(path);
  }
  Image img;
  std::istringstream in(bytes);
  std::string magic;
  int maxval = 0;
  in >> magic >> img.width >> img.height >> maxval;
  in.get();  // the single whitespace before the raster
  if ((magic != "P5" && magic != "P6") || maxval != 255 || img.width <= 0 || img.height <= 0) {
    ADD_FAILURE() << path << ": not an 8-bit binary PNM (" << magic << ")";
    return {};
  }
  img.channels = magic == "P5" ? 1 : 3;
  img.data.resize(size_t(img.width) * img.height * img.channels);
  in.read(reinterpret_cast<char*>(img.data.data()), std::streamsize(img.data.size()));
  if (in.gcount() != std::streamsize(img.data.size())) {
    ADD_FAILURE() << path << ": short raster";
    return {};
  }
  return img;
}

namespace detail {
inline raster::DeviceMap device_map(const forest::Forest& f, int width, int height) {
  raster::DeviceMap m;
  m.scale = height / (2 * f.camera.half_height);
  m.ox = width / 2.0;
  m.oy = height / 2.0;
  return m;
}
}  // namespace detail

// As the drivers map the image plane onto W x H: [-w, w] onto the width and [-h, h] onto the
// height (a size of nearly the scene's aspect stretched by under a pixel), so that the pixels of
// a forest built for W x H (fit_to_output) are the device's.
inline raster::DeviceMap drawn_device_map(const forest::Forest& f, int width, int height) {
  raster::DeviceMap m;
  m.scale = width / (2 * f.camera.half_width);
  m.y_stretch = (height / (2 * f.camera.half_height)) / m.scale;
  m.ox = width / 2.0;
  m.oy = height / 2.0;
  return m;
}

// `map`: detail::device_map unless given.
inline std::vector<double> reference_raster(const forest::Forest& f, int width, int height,
                                            const raster::DeviceMap* given = nullptr) {
  raster::BandRaster band(width, height);
  band.begin(0, height);
  const raster::DeviceMap map = given ? *given : detail::device_map(f, width, height);
  for (const forest::Patch& p : f.subdivision) band.add_patch(p, map);
  std::vector<double> rgb;
  band.resolve(f.background, rgb);
  return rgb;
}

// The reference picture: the PNG driver (exact area coverage, 8 bits) at W x H.
inline Image reference_png(const forest::Forest& f, int width, int height,
                           const std::string& path) {
  drivers::DriverOptions o;
  o.width_px = width, o.height_px = height;
  run_driver("png", f, o, path);
  return read_image(path);
}

// Mean over pixels and channels of |a - b| (values in [0, 1]).
inline double mean_abs_difference(const Image& a, const Image& b) {
  if (a.data.empty() || a.width != b.width || a.height != b.height) {
    ADD_FAILURE() << "size mismatch: " << a.width << "x" << a.height << " vs " << b.width << "x"
                  << b.height;
    return 1;
  }
  double sum = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < 3; ++c) sum += std::abs(a.value(x, y, c) - b.value(x, y, c));
  return sum / (3.0 * a.width * a.height);
}

inline double mean_abs_difference(const Image& image, const std::vector<double>& reference) {
  if (image.data.empty() || reference.size() != size_t(image.width) * image.height * 3) {
    ADD_FAILURE() << "size mismatch: image " << image.width << "x" << image.height << ", reference "
                  << reference.size() / 3 << " pixels";
    return 1;
  }
  double sum = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      for (int c = 0; c < 3; ++c) {
        double ref = reference[(size_t(y) * image.width + x) * 3 + c];
        ref = ref > 0 ? (ref < 1 ? ref : 1) : 0;
        sum += std::abs(image.value(x, y, c) - ref);
      }
  return sum / (3.0 * image.width * image.height);
}

inline std::vector<forest::Point> boundary_samples(const forest::Forest& f, int width, int height,
                                                   double step_px) {
  const raster::DeviceMap map = detail::device_map(f, width, height);
  std::vector<forest::Point> out;
  for (const forest::Patch& p : f.subdivision)
    for (const forest::Loop& loop : p.boundary)
      for (const forest::Bezier& b : loop.segments) {
        auto at = [&](double t) { return map.apply(forest::bezier_point(b, t)); };
        // Chord length at 64 steps is a good enough estimate for the sample count.
        double len = 0;
        forest::Point prev = at(0);
        for (int i = 1; i <= 64; ++i) {
          const forest::Point q = at(i / 64.0);
          len += std::hypot(q.x - prev.x, q.y - prev.y);
          prev = q;
        }
        const int n = std::max(1, int(std::ceil(len / step_px)));
        for (int i = 0; i < n; ++i) out.push_back(at(double(i) / n));
      }
  return out;
}

}  // namespace catoptric::test
