// The forest: the CTM's device- and resolution-independent result, and the only thing drivers
// see. Plain types only (no GLM, no CGAL), so drivers and file readers depend on nothing else.
//
// Coordinates are the spec's image-plane coordinates: x in [-w, w] rightwards, y in [-h, h]
// upwards (w = h * image_width / image_height). A driver maps them to its device with
// drivers/common/page_geometry.hpp, never distorting the picture.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace catoptric::forest {

struct Point {
  double x = 0, y = 0;
};

struct Colour {
  double r = 0, g = 0, b = 0;  // linear, unclamped; drivers clamp to [0, 1] on output
};
// Channel k (0 r, 1 g, 2 b), for per-channel loops.
inline double channel(const Colour& c, int k) { return k == 0 ? c.r : k == 1 ? c.g : c.b; }
inline double& channel(Colour& c, int k) { return k == 0 ? c.r : k == 1 ? c.g : c.b; }

// A cubic Bezier segment. Straight pieces (the vertical sides of trapezoids) are cubics with
// control points on the chord at 1/3 and 2/3.
struct Bezier {
  Point p[4];
};

// A reference to one of Forest::chains, walked backwards when `reversed`.
struct ChainRef {
  uint32_t chain = 0;
  bool reversed = false;
};

// A closed boundary curve: segments chained end to start, the last ending where the first
// begins. Outer loops run counter-clockwise, holes clockwise; fill with the nonzero rule.
// `chains`, when set, says which shared chains the segments were assembled from (in order):
// the file stores each chain once, so neighbouring patches share their boundary exactly.
struct Loop {
  std::vector<Bezier> segments;
  std::vector<ChainRef> chains;
};

// The thesis's curvilinear trapezoid: the set { (x, y) : x0 <= x <= x1, bottom(x) <= y <= top(x) }.
// `bottom` and `top` are x-monotone chains of cubics running left to right from x0 to x1.
// A side of zero height (a pointed end) is allowed; the chains never cross.
// `bottom_chains` / `top_chains`, when set, are the shared chains the sides were cut from:
// each side is those chains, oriented left to right, restricted to x0 <= x <= x1.
struct Trapezoid {
  double x0 = 0, x1 = 0;
  std::vector<Bezier> bottom, top;
  std::vector<ChainRef> bottom_chains, top_chains;
};

// Colour over a patch. Flat shading: one constant. Phong: a mesh of Coons patches whose
// corner colours are exact samples of the shading along the patch's ray chain, subdivided
// until bilinear interpolation is within Forest::colour_tolerance everywhere.
struct CoonsPatch {
  // Boundary in the order PDF shading type 6 uses: edges[0] from corner 0 to 1, edges[1]
  // from 1 to 2, edges[2] from 2 to 3, edges[3] from 3 back to 0.
  Bezier edges[4];
  Colour corners[4];  // colour at corners 0, 1, 2, 3
};

struct ColourField {
  Colour constant;                // used when mesh is empty
  std::vector<CoonsPatch> mesh;   // covers the patch's region exactly when non-empty
  // The mesh's compact form, when it has one (src/forest/mesh_tree.hpp): `mesh` is then
  // expand_mesh_tree(mesh_columns(patch.trapezoids), tree, tree_colours), and the file stores
  // only these.
  std::vector<uint8_t> tree;
  std::vector<Colour> tree_colours;
  // Compact: the tree without its expanded `mesh`, as ForestSource::forest_compact() reads it
  // (the expansion is most of a phong forest's memory, and drivers that paint the exact field
  // never use it). `compact_mean` is then mean_colour(), and patch_mesh() (mesh_tree.hpp)
  // expands the mesh where a driver needs it.
  Colour compact_mean;
  // Made for the exact rasteriser alone (methods/ctm/forest_convert.hpp, ForestUse::kRaster):
  // the patch shows its node's exact field (Forest::shading, forest/shading_field.hpp), which
  // the rasteriser evaluates itself, so no mesh was made; `constant` is the patch's colour.
  // Never written to a file.
  bool exact_only = false;
  bool compact() const { return mesh.empty() && !tree.empty(); }
  bool is_constant() const { return mesh.empty() && tree.empty() && !exact_only; }
};

// The mean of the corner colours of a colour field's mesh (its constant when flat).
Colour mean_colour(const ColourField& field);
// Drops the expanded mesh of a field that has a tree, keeping its mean (ColourField::compact).
void make_compact(ColourField& field);

// A visible region of one node.
struct Patch {
  uint32_t node = 0;              // index into Forest::nodes
  std::vector<Loop> boundary;     // the region, as closed loops (nonzero rule)
  std::vector<Trapezoid> trapezoids;  // the same region, decomposed
  ColourField colour;             // additive view: the node's own contribution;
                                  // subdivision view: the summed colour seen there
  double y_min = 0, y_max = 0;    // bounding box, for the y-index and culling
  double x_min = 0, x_max = 0;
};

// One reflection: `string` spells it with sphere indices, the reflected sphere first and
// the one seen directly last (the thesis's notation: "BA" is B seen in A).
struct Node {
  int32_t parent = -1;            // -1 for a base sphere (level 0)
  uint32_t level = 0;             // string.size() - 1
  std::vector<uint32_t> string;   // sphere indices
  Colour own;                     // this node's own colour contribution (flat: product of
                                  // reflectances of the mirrors times the sphere's colour)
};

enum class Projection : uint8_t { kPerspective = 0, kOrthographic = 1 };

struct CameraFrame {
  Projection projection = Projection::kPerspective;
  double eye[3] = {0, 0, 0}, forward[3] = {0, 0, -1}, right[3] = {1, 0, 0}, up[3] = {0, 1, 0};
  double half_width = 1, half_height = 1;  // w, h of the image plane
};

// What the build considered at one level of the tree (optional STAT section of the file).
struct BuildLevelStats {
  uint64_t possible = 0;             // n (n - 1)^level reflections
  uint64_t traced = 0;               // candidates whose region was traced
  uint64_t built = 0;                // nodes in the forest
  uint64_t empty = 0;                // region empty or hidden
  uint64_t pruned_area = 0;          // visible, but smaller than an output pixel
  uint64_t pruned_contribution = 0;  // could change no channel by half a grey level
};

// What the exact colour field of a phong forest needs (optional section SHAD of the file): the
// spec's shading model (scene/shading.hpp) and the spheres' geometry and materials, so a driver
// can evaluate any node's field anywhere (forest/shading_field.hpp) instead of only sampling
// its colour mesh.
struct ShadingLight {
  double direction[3] = {0, 0, 1};  // unit, towards the light
  Colour colour;
};
struct ShadingSphere {
  double centre[3] = {0, 0, 0};
  double radius = 1;
  Colour colour;
  double reflectance = 0, diffuse = 1, specular = 0, shininess = 32;
};
struct SceneShading {
  double ambient = 0;
  std::vector<ShadingLight> lights;
  std::vector<ShadingSphere> spheres;  // one per Forest::sphere_names entry
};

struct Forest {
  CameraFrame camera;
  uint32_t image_width = 512, image_height = 512;  // the scene's default raster, fixes aspect
  double tolerance = 0;         // geometric error bound, in image-plane units
  double colour_tolerance = 0;  // colour field error bound, per channel
  uint32_t max_depth = 0;
  Colour background;
  std::vector<std::string> sphere_names;
  std::vector<Node> nodes;
  // Shared boundary geometry: chains of cubics, each x-monotone (every segment's control
  // points have non-decreasing or non-increasing x along the chain), that the patches' loops
  // and trapezoid sides reference. Empty when the patches carry only their own segments.
  std::vector<std::vector<Bezier>> chains;
  // Additive tree: patches[i].colour is node's own contribution, summed over all
  // patches covering a point (plus background where the eye ray escapes).
  std::vector<Patch> additive;
  // Planar subdivision: every image point lies in exactly one patch (or in none, where the
  // background shows), whose colour is the full colour seen there.
  std::vector<Patch> subdivision;
  // Per level, index = level; empty when the file has no STAT section.
  std::vector<BuildLevelStats> build_stats;
  // Phong forests from the CTM: the shading model; absent for flat forests and version 3 files.
  std::optional<SceneShading> shading;

  // Spells node i's string with sphere names: single-character names concatenated ("BA"),
  // otherwise dot-separated ("Mol12.Mol3").
  std::string node_name(uint32_t node) const;
  // A limb estimate (forest-format.md, NODE): its string repeats its mirror's sphere ("AA"). It
  // has one flat colour in both views; its chain has no colour field.
  bool is_estimate(uint32_t node) const {
    const std::vector<uint32_t>& s = nodes.at(node).string;
    return s.size() >= 2 && s[0] == s[1];
  }
  // The node whose cell node's patches are part of: a limb estimate's mirror, else the node.
  uint32_t cell_owner(uint32_t node) const {
    return is_estimate(node) ? uint32_t(nodes.at(node).parent) : node;
  }
};

// The grid a forest file stores coordinates on: q = 2 h / 2^bits, bits the smallest in 8..48
// with q <= tolerance / 4 (48 for tolerance 0). Rounding to it moves a point by <= tol / 8.
uint32_t file_grid_bits(double half_height, double tolerance);
double file_grid_step(double half_height, double tolerance);
inline Point snap_to_grid(const Point& p, double q) {
  return {double(int64_t(std::llround(p.x / q))) * q, double(int64_t(std::llround(p.y / q))) * q};
}

// The point a fraction t of the way from a to b.
inline Point lerp(const Point& a, const Point& b, double t) {
  return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t};
}

// The segment's point at parameter t (Bernstein form).
inline Point bezier_point(const Bezier& b, double t) {
  const double s = 1 - t;
  const double c0 = s * s * s, c1 = 3 * s * s * t, c2 = 3 * s * t * t, c3 = t * t * t;
  return {c0 * b.p[0].x + c1 * b.p[1].x + c2 * b.p[2].x + c3 * b.p[3].x,
          c0 * b.p[0].y + c1 * b.p[1].y + c2 * b.p[2].y + c3 * b.p[3].y};
}

// de Casteljau split of a segment at parameter t.
void split_bezier(const Bezier& c, double t, Bezier& left, Bezier& right);

// A straight segment from a to b (grid points of step q) as the file stores it: its inner
// control points are the grid points nearest the chord's thirds (docs/forest-format.md), so a
// straight segment costs one point in the file and reads back bit for bit.
Bezier straight_on_grid(const Point& a, const Point& b, double q);
bool is_straight_on_grid(const Bezier& c, double q);

// Snaps every control point of the chains to the grid of step q, keeping each chain joined
// (a segment's P0 is the previous segment's P3). A straight segment (inner points on the
// chord's thirds) stays straight: its inner points become straight_on_grid's.
void snap_chains(std::vector<std::vector<Bezier>>& chains, double q);

// The order a file stores chains in: new chain k is chain order[k].chain, walked backwards
// when order[k].reversed. Chains come in the order the loops (as listed) first use them, in the
// direction that first use walks them; chains no loop uses follow, as they were. So a loop's
// chains are mostly stored one after another, each starting where the one before ended, and
// applying the order to chains already in it changes nothing.
std::vector<ChainRef> chain_storage_order(size_t chain_count,
                                          const std::vector<const std::vector<ChainRef>*>& loops);

// The patch's box: the extremes of every control point of its boundary and its mesh (so a
// driver can trust it for culling). The file does not store boxes; readers derive them so.
void fit_box_to_geometry(Patch& p);

// The value a colour has once stored as float32.
Colour round_to_f32(const Colour& c);

// Flat subdivision colours follow from the additive tree: a cell of node n shows
//   background + sum over the path from n's base sphere down to n of contribution(m),
// summed in that order in double precision, where contribution(m) is the constant colour of
// m's first additive patch when that patch is flat. The file stores such a cell's colour as
// "derived" (mesh kind 3), so it costs nothing. Contributions are read as float32, as stored.
std::vector<std::optional<Colour>> flat_contributions(const std::vector<Patch>& additive, size_t node_count);
// The same, from the additive patches given one at a time in their order.
struct FlatContributions {
  explicit FlatContributions(size_t node_count) : colours(node_count), seen(node_count, false) {}
  void add(const Patch& p);
  std::vector<std::optional<Colour>> colours;
  std::vector<bool> seen;
};
std::optional<Colour> derived_cell_colour(const std::vector<Node>& nodes, const Colour& background,
                                          const std::vector<std::optional<Colour>>& contributions,
                                          uint32_t node);

// The parameter where a segment whose x increases along it reaches x (bisection: robust on
// any input).
double segment_t_at_x(const Bezier& c, double x);
// segment_t_at_x's bisection, a few halvings at a time: after any number of them the parameter
// it returns lies in [lo, hi], and narrowing on to kHalvings gives it bit for bit.
struct TAtXSearch {
  static constexpr int kHalvings = 60;
  double lo = 0, hi = 1;
  int halvings = 0;  // done so far
  bool done() const { return halvings >= kHalvings; }
  double t() const { return 0.5 * (lo + hi); }  // segment_t_at_x's result once done()
};
void narrow_t_at_x(const Bezier& c, double x, TAtXSearch& s, int halvings);

// The chain walked in the reference's direction.
std::vector<Bezier> oriented_chain(const std::vector<std::vector<Bezier>>& chains, ChainRef ref);
// A loop's segments: its chains concatenated.
std::vector<Bezier> assemble_loop(const std::vector<std::vector<Bezier>>& chains,
                                  const std::vector<ChainRef>& refs);
// A trapezoid side: the chains, oriented (they must run left to right), cut to [x0, x1] by
// de Casteljau splits at the parameters where x = x0 and x = x1. Segments outside are dropped.
std::vector<Bezier> restrict_to_slab(const std::vector<std::vector<Bezier>>& chains,
                                     const std::vector<ChainRef>& refs, double x0, double x1);

}  // namespace catoptric::forest
