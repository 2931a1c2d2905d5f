// Flat Coons pieces (svg/coons_pieces.hpp), tested where they are weakest: a curved patch with
// a steep, non-linear (bilinear with twist) colour field. The pieces must tile the patch
// exactly (summed coverage equals the patch's, from the exact coverage rasteriser) and their
// flat colours must stay within the stated tolerance of the bilinear field.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/coons_pieces.hpp"
#include "raster/coverage_raster.hpp"

namespace catoptric::test {
namespace {

using forest::Bezier;
using forest::Colour;
using forest::CoonsPatch;
using forest::Point;

Point bez(const Bezier& b, double t) {
  const double s = 1 - t;
  return {s * s * s * b.p[0].x + 3 * s * s * t * b.p[1].x + 3 * s * t * t * b.p[2].x +
              t * t * t * b.p[3].x,
          s * s * s * b.p[0].y + 3 * s * s * t * b.p[1].y + 3 * s * t * t * b.p[2].y +
              t * t * t * b.p[3].y};
}

// Signed area enclosed by a closed chain of cubics (Green: 1/2 \oint x dy - y dx). The
// integrand is a degree-5 polynomial in t, so 3-point Gauss-Legendre is exact.
double exact_area(const Bezier* b, size_t n) {
  const double gx[3] = {0.5 - 0.5 * std::sqrt(0.6), 0.5, 0.5 + 0.5 * std::sqrt(0.6)};
  const double gw[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};
  double a = 0;
  for (size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      const double t = gx[k], s = 1 - t;
      const Point q = bez(b[i], t);
      const double dx =
          3 * (s * s * (b[i].p[1].x - b[i].p[0].x) + 2 * s * t * (b[i].p[2].x - b[i].p[1].x) +
               t * t * (b[i].p[3].x - b[i].p[2].x));
      const double dy =
          3 * (s * s * (b[i].p[1].y - b[i].p[0].y) + 2 * s * t * (b[i].p[2].y - b[i].p[1].y) +
               t * t * (b[i].p[3].y - b[i].p[2].y));
      a += gw[k] * 0.5 * (q.x * dy - q.y * dx);
    }
  return a;
}

// A bulging quadrilateral in [-0.8, 0.8]^2 with colours from black to white and a twist.
CoonsPatch curved_patch() {
  CoonsPatch p;
  const Point c[4] = {{-0.7, -0.6}, {0.75, -0.7}, {0.6, 0.7}, {-0.65, 0.6}};
  const Point bulge[4] = {{0, -0.15}, {0.15, 0}, {0, 0.12}, {-0.1, 0}};
  for (int k = 0; k < 4; ++k) {
    const Point a = c[k], b = c[(k + 1) % 4];
    p.edges[k].p[0] = a;
    p.edges[k].p[1] = {a.x + (b.x - a.x) / 3 + bulge[k].x, a.y + (b.y - a.y) / 3 + bulge[k].y};
    p.edges[k].p[2] = {a.x + 2 * (b.x - a.x) / 3 + bulge[k].x * 0.5,
                       a.y + 2 * (b.y - a.y) / 3 + bulge[k].y * 0.5};
    p.edges[k].p[3] = b;
  }
  p.corners[0] = {0, 0, 0};
  p.corners[1] = {1, 0, 0.2};
  p.corners[2] = {0.1, 1, 1};
  p.corners[3] = {1, 1, 0};
  return p;
}

TEST(VectorCoonsPieces, PointMatchesCoonsFormula) {
  const CoonsPatch p = curved_patch();
  // S = (1-v) B(u) + v T(u) + (1-u) L(v) + u R(v) - bilinear corners, written out directly.
  for (double u : {0.0, 0.2, 0.5, 0.9, 1.0})
    for (double v : {0.0, 0.3, 0.5, 0.7, 1.0}) {
      const Point b = bez(p.edges[0], u), t = bez(p.edges[2], 1 - u);
      const Point l = bez(p.edges[3], 1 - v), r = bez(p.edges[1], v);
      const Point* c[4] = {&p.edges[0].p[0], &p.edges[1].p[0], &p.edges[2].p[0], &p.edges[3].p[0]};
      auto coord = [&](double Point::*m) {
        return (1 - v) * b.*m + v * t.*m + (1 - u) * l.*m + u * r.*m -
               ((1 - u) * (1 - v) * c[0]->*m + u * (1 - v) * c[1]->*m + u * v * c[2]->*m +
                (1 - u) * v * c[3]->*m);
      };
      const Point s = drivers::coons_point(p, u, v);
      EXPECT_NEAR(s.x, coord(&Point::x), 1e-12) << u << "," << v;
      EXPECT_NEAR(s.y, coord(&Point::y), 1e-12) << u << "," << v;
    }
}

TEST(VectorCoonsPieces, PiecesTileThePatchWithinColourTolerance) {
  const CoonsPatch p = curved_patch();
  std::vector<drivers::FlatPiece> pieces;
  const double tol = drivers::kPieceColourTolerance;
  drivers::coons_flat_pieces(p, tol, pieces);
  // The field spans a full range per channel: at least 1 / (2 tol) pieces along some direction.
  EXPECT_GE(pieces.size(), size_t(1 / (2 * tol)));
  EXPECT_LE(pieces.size(), size_t(1) << 20);
  const int W = 200, H = 200;
  raster::DeviceMap map;
  map.scale = 100, map.ox = 100, map.oy = 100;
  // Reference: the mesh itself (bilinear colour on 0.5 px leaves) and the patch's outline.
  forest::Patch mesh_patch;
  mesh_patch.colour.mesh = {p};
  forest::Loop outline;
  for (const Bezier& e : p.edges) outline.segments.push_back(e);
  mesh_patch.boundary = {outline};
  raster::BandRaster ref(W, H), got(W, H);
  ref.begin(0, H);
  ref.add_patch(mesh_patch, map);
  got.begin(0, H);
  for (const drivers::FlatPiece& piece : pieces) {
    forest::Loop loop;
    loop.segments.assign(piece.edges, piece.edges + 4);
    got.add_region({loop}, map, piece.colour);
  }
  std::vector<double> ref_rgb, got_rgb;
  ref.resolve({0, 0, 0}, ref_rgb);
  got.resolve({0, 0, 0}, got_rgb);
  raster::BandRaster outline_only(W, H);
  outline_only.begin(0, H);
  outline_only.add_region({outline}, map, {1, 1, 1});
  double area_ref = 0, area_got = 0, worst_cov = 0, worst_colour = 0;
  for (int i = 0; i < W * H; ++i) {
    const double cr = outline_only.coverage()[i], cg = got.coverage()[i];
    area_ref += cr, area_got += cg;
    // Pieces' outer edges are sub-curves of the patch's edges, flattened at other points:
    // coverage may differ by the flattening tolerance times the boundary length in the pixel.
    worst_cov = std::max(worst_cov, std::abs(cr - cg));
    if (cr > 0.999 && cg > 0.999)
      for (int c = 0; c < 3; ++c)
        worst_colour = std::max(worst_colour, std::abs(ref_rgb[3 * i + c] - got_rgb[3 * i + c]));
  }
  // Rasterised areas agree up to the flattening (1/64 px chords on a ~600 px outline lose up
  // to ~6 px² on the coarser outline); the exact areas of the pieces sum to the patch's.
  EXPECT_NEAR(area_got, area_ref, 3e-4 * area_ref);
  double pieces_area = 0;
  for (const drivers::FlatPiece& piece : pieces) {
    const double a = exact_area(piece.edges, 4);
    EXPECT_GT(a, 0);  // counter-clockwise like the patch, no folds
    pieces_area += a;
  }
  const double patch_area = exact_area(p.edges, 4);
  EXPECT_NEAR(pieces_area, patch_area, 1e-12 * pieces.size());
  EXPECT_LE(worst_cov, 0.05);
  // Interior pixels: both rasters average over the pixel, so the difference is the piece error
  // (tol) plus the reference's own leaf error (0.5 px leaves coloured at their centres:
  // <= 0.5 px * gradient, the gradient here <= ~1.5 per 140 px).
  std::printf("  %zu pieces, worst interior colour difference %.3f/255\n", pieces.size(),
              worst_colour * 255);
  EXPECT_LE(worst_colour, tol + 0.5 * 1.5 / 140) << "worst " << worst_colour * 255 << "/255";
}

TEST(VectorCoonsPieces, ConstantFieldIsOnePiece) {
  CoonsPatch p = curved_patch();
  for (Colour& c : p.corners) c = {0.3, 0.4, 0.5};
  std::vector<drivers::FlatPiece> pieces;
  drivers::coons_flat_pieces(p, drivers::kPieceColourTolerance, pieces);
  ASSERT_EQ(pieces.size(), 1u);
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j) {
      EXPECT_DOUBLE_EQ(pieces[0].edges[k].p[j].x, p.edges[k].p[j].x);
      EXPECT_DOUBLE_EQ(pieces[0].edges[k].p[j].y, p.edges[k].p[j].y);
    }
  EXPECT_DOUBLE_EQ(pieces[0].colour.g, 0.4);
}

}  // namespace
}  // namespace catoptric::test
