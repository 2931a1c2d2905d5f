// Region::components() against the region itself: the components partition it, every point
// of the region lying in exactly one and no other point in any. Checked where Clipper's tree
// goes wrong: a cell with pixel squares cut from it along its outline, as the CTM's limb
// estimates cut theirs (src/methods/shared/limb_estimates.cpp), where loops touch at corners and
// run together along the outline within a grid unit or two.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "region/region.hpp"
#include "region/region_locator.hpp"
#include "test_support.hpp"

namespace catoptric {
namespace {

using test::disc;

// The winding number of the loops about p (p off every edge).
int winding(const std::vector<Polygon>& loops, Vec2 p) {
  int w = 0;
  for (const Polygon& l : loops)
    for (size_t i = 0; i < l.size(); ++i) {
      const Vec2 a = l[i], b = l[(i + 1) % l.size()];
      const double cross = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
      if (a.y <= p.y && b.y > p.y && cross > 0) ++w;
      if (a.y > p.y && b.y <= p.y && cross < 0) --w;
    }
  return w;
}

// An atom's cell at 800 px: a disc a few pixels across with two nearer discs cut from it, and
// some of the pixels its outline crosses cut from it (each pixel's part of the cell).
struct PixelCut {
  Region cell, rest;
  std::vector<Region> pieces;
};
PixelCut pixel_cut(std::mt19937& rng, const Grid& g) {
  std::uniform_real_distribution<double> u(0, 1);
  const double px = 2 * 0.382 / 800;
  const Vec2 c{-0.2 + 0.4 * u(rng), -0.2 + 0.4 * u(rng)};
  const double r = px * (2 + 6 * u(rng));
  Region cell = Region::from_loops(g, {disc(c, r, 64 + int(192 * u(rng)))});
  for (int k = 0; k < 2; ++k) {
    const double a = 2 * std::acos(-1.0) * u(rng);
    const Vec2 f = c + 1.4 * r * Vec2(std::cos(a), std::sin(a));
    cell = cell.subtract(Region::from_loops(g, {disc(f, r * (0.5 + 0.5 * u(rng)), 96)}));
  }
  PixelCut out{cell, cell, {}};
  const Vec2 origin{px * u(rng), px * u(rng)};
  const BBox2 b = cell.bbox();
  std::vector<const Region*> cut;
  for (double y = origin.y + px * std::floor((b.y0 - origin.y) / px); y < b.y1; y += px)
    for (double x = origin.x + px * std::floor((b.x0 - origin.x) / px); x < b.x1; x += px) {
      const Region piece = Region::rectangle(g, x, y, x + px, y + px).intersect(cell);
      if (piece.empty() || piece.area() > 0.999 * px * px || u(rng) < 0.3) continue;
      out.pieces.push_back(piece);
    }
  for (const Region& p : out.pieces) cut.push_back(&p);
  out.rest = cell.subtract_all(cut);
  return out;
}

TEST(RegionComponents, PartitionTheRegionWherePixelsAreCutAlongItsOutline) {
  const Grid g(0.268);
  std::mt19937 rng(20261224);
  std::uniform_real_distribution<double> u(0, 1);
  size_t points = 0, trials = 0, pieces = 0;
  // 6 000 cells: the first version of components() failed at two of them (cells 3 088 and
  // 4 355), none of the first 3 000.
  for (int trial = 0; trial < 6000; ++trial) {
    const PixelCut pc = pixel_cut(rng, g);
    if (pc.rest.empty()) continue;
    ++trials, pieces += pc.pieces.size();
    const std::vector<Region> comps = pc.rest.components();
    // The truth at a point: in the cell and in none of the pieces cut from it. Each component
    // is held to it under the nonzero rule, Region's own (and the rasteriser's): its loops wind
    // about a point of the cell outside the pieces once, and about every other point not at all.
    const double px = 2 * 0.382 / 800, strip = px;
    const RegionLocator cell(pc.cell, strip);
    std::vector<RegionLocator> cut;
    for (const Region& p : pc.pieces) cut.emplace_back(p, strip);
    std::vector<std::vector<Polygon>> loops;
    for (const Region& k : comps) loops.push_back(k.loops());
    // Points: inside each cut piece, inside each component, and at random.
    std::vector<Vec2> probe;
    for (const Region& p : pc.pieces) probe.push_back(p.interior_point());
    // (Not those of the slivers a grid unit or two wide that Clipper's rounding leaves where a
    // piece's cut runs along the cell's outline, 1e-5 of a pixel or less: their inside points
    // lie within rounding of a piece's edge, on either side of it.)
    for (const Region& k : comps)
      if (k.area() > 1e-4 * px * px) probe.push_back(k.interior_point());
    const BBox2 b = pc.cell.bbox();
    for (int i = 0; i < 200; ++i)
      probe.push_back({b.x0 + (b.x1 - b.x0) * u(rng), b.y0 + (b.y1 - b.y0) * u(rng)});
    for (const Vec2& p : probe) {
      bool truth = cell.contains(p);
      for (const RegionLocator& c : cut) truth = truth && !c.contains(p);
      int in = 0;
      for (const std::vector<Polygon>& l : loops) {
        const int w = winding(l, p);
        // A hole outside its outer loop winds -1 about its inside, which the nonzero rule
        // paints as the component's own: the pixel 92/255 too bright that il2.pdb showed.
        EXPECT_TRUE(w == 0 || w == 1 || (truth && w == -1))
            << "trial " << trial << ": winding " << w;
        in += w != 0;
      }
      EXPECT_EQ(in, truth ? 1 : 0) << "trial " << trial << " at (" << p.x << ", " << p.y << ")";
      ++points;
    }
  }
  std::printf("  %zu cells, %zu pixel pieces cut, %zu points\n", trials, pieces, points);
  EXPECT_GT(trials, 5000u);
}

}  // namespace
}  // namespace catoptric
