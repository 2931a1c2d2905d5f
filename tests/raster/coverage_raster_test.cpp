// The area-coverage rasteriser against closed-form and independently integrated areas.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "fixtures/forest_fixtures.hpp"
#include "forest/memory_forest_source.hpp"
#include "raster/band_render.hpp"
#include "raster/coverage_raster.hpp"
#include "raster/flatten.hpp"

namespace catoptric::raster {
namespace {

using fixtures::Circle;

// Device coordinates = image-plane coordinates with y negated (scale 1, origin at the corner).
const DeviceMap kIdentity{1, 0, 0};

double overlap(double a0, double a1, double b0, double b1) {
  return std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
}

TEST(CoverageRaster, FlattenStaysWithinTolerance) {
  const Circle c{0, 0, 100};
  for (const forest::Bezier& b : fixtures::circle_arc(c, 0.1, 1.2)) {
    std::vector<forest::Point> pts{b.p[0]};
    flatten_cubic(b, 0.01, pts);
    EXPECT_EQ(pts.back().x, b.p[3].x);
    // Chord midpoints of a polyline inscribed in a circle: distance to the circle is the
    // sagitta, which must not exceed the tolerance (plus the cubic's own 7e-8 r error).
    for (size_t k = 0; k + 1 < pts.size(); ++k) {
      const double mx = 0.5 * (pts[k].x + pts[k + 1].x), my = 0.5 * (pts[k].y + pts[k + 1].y);
      EXPECT_LE(c.r - std::hypot(mx, my), 0.01 + 1e-5);
    }
  }
}

TEST(CoverageRaster, SquaresAtSubpixelOffsetsAreExact) {
  const double boxes[][4] = {{3.3, 2.15, 9.71, 11.9},
                             {0.5, 0.5, 1.25, 0.75},
                             {-4, -3, 5.5, 6.01},
                             {7.999, 1e-3, 15.5, 20},
                             {2, 2, 3, 3}};
  for (const auto& bx : boxes) {
    BandRaster band(16, 16);
    band.begin(0, 16);
    // Image-plane y = -device y.
    band.add_region({fixtures::rect_loop(bx[0], -bx[3], bx[2], -bx[1])}, kIdentity, {1, 1, 1});
    for (int j = 0; j < 16; ++j)
      for (int i = 0; i < 16; ++i)
        EXPECT_NEAR(band.coverage()[j * 16 + i],
                    overlap(i, i + 1, bx[0], bx[2]) * overlap(j, j + 1, bx[1], bx[3]), 1e-12)
            << i << "," << j;
  }
}

TEST(CoverageRaster, BandsAgreeWithTheWholeRaster) {
  const Circle c{9.3, -10.7, 6.2};
  BandRaster whole(20, 20), band(20, 5);
  whole.begin(0, 20);
  whole.add_region({fixtures::circle_loop(c)}, kIdentity, {1, 1, 1});
  for (int row0 = 0; row0 < 20; row0 += 5) {
    band.begin(row0, 5);
    band.add_region({fixtures::circle_loop(c)}, kIdentity, {1, 1, 1});
    for (int k = 0; k < 5 * 20; ++k)
      EXPECT_NEAR(band.coverage()[k], whole.coverage()[row0 * 20 + k], 1e-12);
  }
}

// Area of the exact disc inside pixel (i, j), device coordinates, by the composite midpoint
// rule on the clipped chord height (error ~1e-7, far below the rasteriser's bound).
double disc_pixel_area(double cx, double cy, double r, int i, int j) {
  const int n = 4000;
  double a = 0;
  for (int k = 0; k < n; ++k) {
    const double x = i + (k + 0.5) / n, dx = x - cx;
    if (std::abs(dx) >= r) continue;
    const double s = std::sqrt(r * r - dx * dx);
    a += overlap(j, j + 1, cy - s, cy + s) / n;
  }
  return a;
}

TEST(CoverageRaster, DiscMatchesIntegratedAreaPerPixel) {
  const double cx = 20.37, cy = 18.61, r = 13.3;
  BandRaster band(48, 48);
  band.begin(0, 48);
  band.add_region({fixtures::circle_loop({cx, -cy, r})}, kIdentity, {1, 1, 1});
  double total = 0, worst = 0;
  for (int j = 0; j < 48; ++j)
    for (int i = 0; i < 48; ++i) {
      const double got = band.coverage()[j * 48 + i];
      total += got;
      worst = std::max(worst, std::abs(got - disc_pixel_area(cx, cy, r, i, j)));
    }
  // Per pixel: the polygon is within kFlattenTolerancePx (1/256 px) of the curve over at most
  // sqrt(2) px of boundary.
  EXPECT_LT(worst, std::sqrt(2.0) * kFlattenTolerancePx);
  // The inscribed polygon loses at most perimeter * 1/256 px² in all.
  EXPECT_NEAR(total, M_PI * r * r, 2 * M_PI * r * kFlattenTolerancePx);
  EXPECT_LT(total, M_PI * r * r + 1e-6);
}

TEST(CoverageRaster, SubdivisionTilesWithoutSeams) {
  const forest::Forest f = fixtures::fixture_discs();
  const DeviceMap map{320, 320, 240};  // 640 x 480, the fixture's raster
  BandRaster band(640, 480);
  band.begin(0, 480);
  std::vector<double> per_patch_area;
  std::vector<double> before(640 * 480, 0.0);
  for (const forest::Patch& p : f.subdivision) {
    band.add_patch(p, map);
    double a = 0;
    for (int k = 0; k < 640 * 480; ++k) a += band.coverage()[k] - before[k];
    before = band.coverage();
    per_patch_area.push_back(a / (320.0 * 320.0));
  }
  const auto areas = fixtures::fixture_discs_areas();
  for (size_t i = 0; i < areas.size(); ++i) {
    // Area lost by the inscribed polygon: the patch's perimeter (< 2 px per 1/320) times 1/64 px.
    EXPECT_NEAR(per_patch_area[i], areas[i], 8.0 / 64 / 320) << i;
  }
  const auto cs = fixtures::fixture_discs_circles();
  auto in_union = [&](double x, double y) {
    for (const Circle& c : cs)
      if (std::hypot(x - c.cx, y - c.cy) < c.r - 0.03 / 320) return true;
    return false;
  };
  int interior = 0;
  for (int j = 0; j < 480; ++j)
    for (int i = 0; i < 640; ++i) {
      const double cov = band.coverage()[j * 640 + i];
      EXPECT_LE(cov, 1 + 1e-9);
      bool inside = true;
      for (int s = 0; s <= 10 && inside; ++s)
        for (int t = 0; t <= 10 && inside; ++t)
          inside = in_union((i + s / 10.0 - 320) / 320, (240 - j - t / 10.0) / 320);
      if (inside) {
        ++interior;
        ASSERT_NEAR(cov, 1.0, 1e-9) << "seam at pixel " << i << "," << j;
      }
    }
  EXPECT_GT(interior, 50000);
}

TEST(CoverageRaster, RectanglesAndHoleTileExactly) {
  // A 3 x 3 grid of rectangles at fractional edges; the middle one has a disc cut out and the
  // disc drawn as its own patch. Every pixel inside the grid must be covered exactly once.
  const double xs[] = {1.3, 7.7, 12.45, 19.2}, ys[] = {-18.6, -11.1, -6.35, -2.5};
  BandRaster band(24, 24);
  band.begin(0, 24);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      std::vector<forest::Loop> loops{fixtures::rect_loop(xs[a], ys[b], xs[a + 1], ys[b + 1])};
      if (a == 1 && b == 1) {
        forest::Loop hole = fixtures::circle_loop({10, -8.7, 1.9});
        std::reverse(hole.segments.begin(), hole.segments.end());
        for (auto& s : hole.segments) std::swap(s.p[0], s.p[3]), std::swap(s.p[1], s.p[2]);
        loops.push_back(hole);
      }
      band.add_region(loops, kIdentity, {1, 0, 0});
    }
  band.add_region({fixtures::circle_loop({10, -8.7, 1.9})}, kIdentity, {0, 1, 0});
  for (int j = 0; j < 24; ++j)
    for (int i = 0; i < 24; ++i) {
      const double expect = overlap(i, i + 1, 1.3, 19.2) * overlap(j, j + 1, 2.5, 18.6);
      EXPECT_NEAR(band.coverage()[j * 24 + i], expect, 1e-9) << i << "," << j;
    }
}

TEST(CoverageRaster, PhongMeshGivesTheBilinearColour) {
  const forest::Forest f = fixtures::fixture_phong();
  const int n = 500;  // the square's edges fall inside pixels, as do the mesh leaves
  const DeviceMap map{n / 2.0, n / 2.0, n / 2.0};
  BandRaster band(n, 64);
  std::vector<double> rgb;
  for (int row0 = 0; row0 < n; row0 += 64) {
    band.begin(row0, 64);
    for (const auto& p : f.subdivision) band.add_patch(p, map);
    band.resolve(f.background, rgb);
    for (int r = 0; r < band.rows(); ++r)
      for (int i = 0; i < n; ++i) {
        const double x = (i + 0.5 - map.ox) / map.scale,
                     y = (map.oy - (row0 + r + 0.5)) / map.scale;
        const double cov = band.coverage()[r * n + i];
        const double ex = overlap(i, i + 1, n / 4.0, 3 * n / 4.0) *
                          overlap(row0 + r, row0 + r + 1, n / 4.0, 3 * n / 4.0);
        ASSERT_NEAR(cov, ex, 1e-9);
        if (ex < 1) continue;
        const forest::Colour c = fixtures::phong_colour_at(x, y);
        const double* got = &rgb[3 * (r * n + i)];
        // Each pixel gets the bilinear field at its centre; the field is linear here, so that
        // is the pixel's area mean.
        EXPECT_NEAR(got[0], c.r, 1e-9);
        EXPECT_NEAR(got[1], c.g, 1e-9);
        EXPECT_NEAR(got[2], c.b, 1e-9);
      }
  }
}

TEST(CoverageRaster, CurvedCoonsMeshCoversItsRegion) {
  // One Coons patch bounded by four single-cubic quarter arcs of a circle (r = 40 px): its
  // pieces must cover the region bounded by those cubics (area by Green's theorem, exact for
  // cubics with 3-point Gauss-Legendre), with T-junction gaps of at most 1/256 px.
  const double cx = 50.3, cy = -49.6, r = 40, k = 0.5522847498 * r;
  const forest::Point c0{cx + r, cy}, c1{cx, cy + r}, c2{cx - r, cy}, c3{cx, cy - r};
  forest::CoonsPatch cp;
  cp.edges[0] = {{c0, {c0.x, c0.y + k}, {c1.x + k, c1.y}, c1}};
  cp.edges[1] = {{c1, {c1.x - k, c1.y}, {c2.x, c2.y + k}, c2}};
  cp.edges[2] = {{c2, {c2.x, c2.y - k}, {c3.x - k, c3.y}, c3}};
  cp.edges[3] = {{c3, {c3.x + k, c3.y}, {c0.x, c0.y - k}, c0}};
  const forest::Colour corners[4] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  for (int i = 0; i < 4; ++i) cp.corners[i] = corners[i];
  forest::Patch patch;
  patch.colour.mesh.push_back(cp);
  BandRaster band(100, 100);
  band.begin(0, 100);
  band.add_patch(patch, kIdentity);
  double green = 0;
  const double g[3] = {0.5 - std::sqrt(0.15), 0.5, 0.5 + std::sqrt(0.15)},
               w[3] = {5 / 18.0, 8 / 18.0, 5 / 18.0};
  for (const forest::Bezier& b : cp.edges)
    for (int q = 0; q < 3; ++q) {
      const double t = g[q], u = 1 - t;
      const double c[4] = {u * u * u, 3 * u * u * t, 3 * u * t * t, t * t * t};
      const double d[4] = {-3 * u * u, 3 * u * u - 6 * u * t, 6 * u * t - 3 * t * t, 3 * t * t};
      double x = 0, y = 0, dx = 0, dy = 0;
      for (int i = 0; i < 4; ++i)
        x += c[i] * b.p[i].x, y += c[i] * b.p[i].y, dx += d[i] * b.p[i].x, dy += d[i] * b.p[i].y;
      green += w[q] * 0.5 * (x * dy - y * dx);
    }
  double total = 0;
  for (int j = 0; j < 100; ++j)
    for (int i = 0; i < 100; ++i) {
      const double cov = band.coverage()[j * 100 + i];
      total += cov;
      EXPECT_LE(cov, 1 + 1e-9);
      if (std::hypot(i + 0.5 - cx, j + 0.5 + cy) < r - 2) {
        EXPECT_NEAR(cov, 1.0, std::sqrt(2.0) / 256) << i << "," << j;
      }
    }
  EXPECT_NEAR(total, std::abs(green), 2 * M_PI * r / 256 + 1e-6);
}

TEST(CoverageRaster, StreamingIsDeterministicAcrossThreadCounts) {
  const forest::Forest f = fixtures::fixture_many(300);
  std::vector<std::vector<double>> results;
  for (int threads : {1, 2, 3, 5}) {
    forest::MemoryForestSource src(f);
    RasterJob job;
    job.width = 777, job.height = 555;
    job.map = {555 / 1.5, 777 / 2.0, 555 / 2.0};
    job.background = f.background;
    job.threads = threads;
    std::vector<double> img;
    int next_row = 0;
    render_bands(src, job, [&](int row0, int rows, const double* rgb) {
      EXPECT_EQ(row0, next_row);
      next_row += rows;
      img.insert(img.end(), rgb, rgb + size_t(rows) * 777 * 3);
    });
    EXPECT_EQ(next_row, 555);
    results.push_back(img);
  }
  for (size_t k = 1; k < results.size(); ++k) {
    ASSERT_EQ(results[k].size(), results[0].size());
    EXPECT_EQ(
        0, std::memcmp(results[k].data(), results[0].data(), results[0].size() * sizeof(double)));
  }
}

TEST(CoverageRaster, StreamedDiscsMatchTheirAreas) {
  const int n = 48;
  const forest::Forest f = fixtures::fixture_many(n);
  forest::MemoryForestSource src(f);
  RasterJob job;
  job.width = 1024, job.height = 768;
  job.map = {768 / 1.5, 512, 384};
  job.background = f.background;
  const auto cs = fixtures::fixture_many_circles(n);
  // Summed red excess over each disc's grid cell = (own - background) * disc area in px².
  std::vector<double> img;
  render_bands(src, job, [&](int, int rows, const double* rgb) {
    img.insert(img.end(), rgb, rgb + size_t(rows) * 1024 * 3);
  });
  for (int k = 0; k < n; ++k) {
    const Circle& c = cs[k];
    const double s = c.r / 0.4 * job.map.scale;  // cell size in px
    const double px = job.map.ox + c.cx * job.map.scale, py = job.map.oy - c.cy * job.map.scale;
    double red = 0;
    for (int j = int(py - s / 2); j < int(py + s / 2) + 1; ++j)
      for (int i = int(px - s / 2); i < int(px + s / 2) + 1; ++i)
        if (i >= 0 && j >= 0 && i < 1024 && j < 768)
          red += img[3 * (size_t(j) * 1024 + i)] - f.background.r;
    const double area_px = M_PI * std::pow(c.r * job.map.scale, 2);
    EXPECT_NEAR(red, (f.nodes[k].own.r - f.background.r) * area_px,
                2 * M_PI * c.r * job.map.scale * kFlattenTolerancePx + 1e-6)
        << k;
  }
}

}  // namespace
}  // namespace catoptric::raster
