#include "methods/ctm/forest_convert.hpp"

#include <algorithm>

#include "core/parallel_for.hpp"
#include "forest/trapezoids.hpp"
#include "methods/ctm/colour_mesh.hpp"
#include "methods/ctm/forest_values.hpp"
#include "methods/ctm/loop_weld.hpp"
#include "methods/ctm/shared_chains.hpp"
#include "region/chain_shading.hpp"
#include "region/traced_region.hpp"
#include "scene/camera.hpp"

namespace catoptric {
namespace {

std::vector<forest::Bezier> polyline(const std::vector<Vec2>& pts, bool closed) {
  std::vector<forest::Bezier> out;
  const size_t n = pts.size();
  for (size_t i = 0; i + 1 < n; ++i) out.push_back(straight_cubic(pts[i], pts[i + 1]));
  if (closed && n > 1) out.push_back(straight_cubic(pts[n - 1], pts[0]));
  return out;
}

// `field`, when set, makes the patch's colour a Coons mesh of it (phong shading). Boundaries
// come from the forest's shared chains (always, for the CTM's own polygons; the polygon itself
// is the fallback), and the trapezoids are the canonical decomposition of those chains, the
// same a file reader derives (src/forest/trapezoids.hpp).
// `vertices`: each loop's vertices as shared.add_loops registered them.
forest::Patch make_patch(uint32_t node, const std::vector<Polygon>& loops,
                         const std::vector<std::vector<int>>& vertices, const Rgb& colour,
                         const SharedChains& shared,
                         const std::vector<std::vector<forest::Bezier>>& chains,
                         const ColourSample* field = nullptr, const MeshOptions* mesh = nullptr,
                         ForestUse use = ForestUse::kDrawing) {
  forest::Patch p;
  p.node = node;
  for (size_t k = 0; k < loops.size(); ++k) {
    forest::Loop loop;
    loop.chains = shared.loop_refs(vertices[k]);
    if (loop.chains.empty())
      loop.segments = polyline(loops[k], true);
    else
      loop.segments = forest::assemble_loop(chains, loop.chains);
    p.boundary.push_back(std::move(loop));
  }
  // What `use` keeps (forest_convert.hpp): trapezoids for drawing; a phong mesh expanded but
  // for the file, compact for the vector drivers.
  // The exact rasteriser paints a phong cell with its node's exact field and never reads its
  // mesh or its trapezoids (raster/coverage_raster.hpp, use_exact_field): neither is made.
  const bool exact_only = field && use == ForestUse::kRaster;
  const bool trapezoids = use == ForestUse::kDrawing || use == ForestUse::kVector;
  if (trapezoids || (field && !exact_only))
    p.trapezoids = forest::decompose_trapezoids(chains, p.boundary);
  // Stored as float32: rounded here so that the forest in memory is the one a reader gets.
  p.colour.constant = forest::round_to_f32(to_colour(colour));
  p.colour.exact_only = exact_only;
  // (For the file the tree alone: a reader expands it, and the expanded pieces lie within the
  // trapezoids, so the patch's box and index rows are the boundary's.)
  if (field && !exact_only)
    colour_mesh(p.trapezoids, *field, *mesh, p.colour, use != ForestUse::kFile);
  forest::fit_box_to_geometry(p);  // as a reader derives it
  if (use == ForestUse::kVector) forest::make_compact(p.colour);
  if (use == ForestUse::kFile) {
    // For the file: its writer stores chain references and rebuilds the geometry from them, so
    // a loop's segments (where it has references) and the trapezoids are not kept.
    std::vector<forest::Trapezoid>().swap(p.trapezoids);
    for (forest::Loop& l : p.boundary)
      if (!l.chains.empty()) std::vector<forest::Bezier>().swap(l.segments);
  }
  return p;
}

// What drivers need to evaluate a node's exact field (forest/shading_field.hpp).
forest::SceneShading shading_model(const Scene& scene) {
  forest::SceneShading sh;
  sh.ambient = scene.ambient;
  for (const Light& l : scene.lights) {
    forest::ShadingLight fl;
    for (int k = 0; k < 3; ++k) fl.direction[k] = l.direction[k];
    fl.colour = to_colour(l.color);
    sh.lights.push_back(fl);
  }
  for (const Sphere& s : scene.spheres) {
    forest::ShadingSphere fs;
    for (int k = 0; k < 3; ++k) fs.centre[k] = s.center[k];
    fs.radius = s.radius;
    fs.colour = to_colour(s.color);
    fs.reflectance = s.reflectance, fs.diffuse = s.diffuse, fs.specular = s.specular,
    fs.shininess = s.shininess;
    sh.spheres.push_back(fs);
  }
  return sh;
}

forest::CameraFrame forest_camera(const Camera& cam) {
  forest::CameraFrame c;
  c.projection = cam.projection() == Projection::kPerspective ? forest::Projection::kPerspective
                                                              : forest::Projection::kOrthographic;
  for (int k = 0; k < 3; ++k) {
    c.eye[k] = cam.eye()[k];
    c.forward[k] = cam.forward()[k];
    c.right[k] = cam.right()[k];
    c.up[k] = cam.up()[k];
  }
  c.half_width = cam.half_width();
  c.half_height = cam.half_height();
  return c;
}

// A flat cell's colour is the background plus its path's additive contributions (the escape
// terms telescope): set it to exactly that sum, so the file stores it as derived.
void derive_flat_cell_colours(forest::Forest& f) {
  const auto contributions = forest::flat_contributions(f.additive, f.nodes.size());
  for (forest::Patch& p : f.subdivision)
    if (const auto c = forest::derived_cell_colour(f.nodes, f.background, contributions, p.node))
      p.colour.constant = *c;
}

// Vertices of all loops, repeats counted.
size_t vertex_count(const std::vector<Polygon>& loops) {
  size_t n = 0;
  for (const Polygon& l : loops) n += l.size();
  return n;
}
template <class Nested>
size_t vertex_count(const std::vector<Nested>& sets) {
  size_t n = 0;
  for (const Nested& s : sets) n += vertex_count(s);
  return n;
}

// The shared chains' cubics within 0.07 tol of the curves, their polygons' chords taken as
// cutting up to kTracedChordTols of tol inside them (region/traced_region.hpp: the tracer's
// chords).
// A cubic off its curve by d darkens or brightens an edge pixel by about d times the contrast
// across it, so at a fifth of tol (0.05 px at the default quarter pixel) a white atom's outline
// on a dark background was up to 10/255 off: PyMOL's il2.pdb drawn flat at its import size
// (2 084 atoms about 10 px across, 800 x 561), at depth 0, had 1.04% of its pixels more than
// 4/255 off `rt --spp 16`, and 0.35% now (docs/ctm.md, "Edges of small balls"). Fitted with the
// fewest cubics (core/bezier_fit.hpp), five-balls' PDF at 2048 px is 76.3 KiB at 0.07 tol,
// where the bisecting fit made 78.2 KiB at 0.2 tol.
constexpr double kChainFitTols = 0.07;
// Vertices this many grid steps apart, or this near another polygon's edge, are one
// (weld_loops): Clipper rounds each cut to the grid, so a cut's vertex lies within a step of
// the edge it cuts.
constexpr double kWeldSteps = 8;

// The forest's camera, image, names and the build's statistics.
forest::Forest forest_header(const Scene& scene, const CtmResult& ctm) {
  forest::Forest f;
  f.camera = forest_camera(Camera(scene));
  f.image_width = uint32_t(scene.width);
  f.image_height = uint32_t(scene.height);
  f.tolerance = ctm.tol;
  f.max_depth = uint32_t(ctm.max_depth);
  f.background = to_colour(scene.background);
  for (const Sphere& s : scene.spheres) f.sphere_names.push_back(s.name);
  for (const CtmLevelStats& l : ctm.levels)
    f.build_stats.push_back(
        {l.possible, l.candidates, l.built, l.empty, l.pruned_area, l.pruned_contribution});
  return f;
}

// Neighbours' polygons made to share their vertices (loop_weld.hpp), within a few grid steps:
// the rounding of Clipper's cuts.
void weld_patch_loops(std::vector<std::vector<Polygon>>& node_loops,
                      std::vector<std::vector<std::vector<Polygon>>>& cell_loops,
                      const CtmResult& ctm, int threads) {
  std::vector<Polygon*> all;
  for (std::vector<Polygon>& loops : node_loops)
    for (Polygon& l : loops) all.push_back(&l);
  for (std::vector<std::vector<Polygon>>& pieces : cell_loops)
    for (std::vector<Polygon>& loops : pieces)
      for (Polygon& l : loops) all.push_back(&l);
  weld_loops(all, kWeldSteps * ctm.grid.unit, 4 * ctm.tol, threads);
}

}  // namespace

forest::Forest ctm_to_forest(const Scene& scene, const CtmResult& ctm, int threads, ForestUse use) {
  forest::Forest f = forest_header(scene, ctm);
  const Camera cam(scene);
  const bool phong = scene.shading == Shading::kPhong;
  MeshOptions mesh;
  mesh.min_size = 4 * ctm.tol;  // one output pixel: finer pieces change no pixel
  f.colour_tolerance = phong ? mesh.colour_tol : 0;
  if (phong) f.shading = shading_model(scene);
  // Every patch's polygons first, so that the shared chains see all of them.
  std::vector<std::vector<Polygon>> node_loops(ctm.nodes.size());
  std::vector<std::vector<std::vector<Polygon>>> cell_loops(ctm.nodes.size());  // per component
  SharedChains shared(ctm.grid, kChainFitTols * ctm.tol, kTracedChordTols * ctm.tol, !phong);
  parallel_for(ctm.nodes.size(), threads, [&](size_t i) {
    node_loops[i] = ctm.nodes[i].visible.loops();
    for (const Region& piece : ctm.cells[i].components()) cell_loops[i].push_back(piece.loops());
  });
  weld_patch_loops(node_loops, cell_loops, ctm, threads);
  shared.reserve(vertex_count(node_loops) + vertex_count(cell_loops));
  // In node order, so that the chains do not depend on the thread count.
  std::vector<std::vector<std::vector<int>>> node_vertices(ctm.nodes.size());
  std::vector<std::vector<std::vector<std::vector<int>>>> cell_vertices(ctm.nodes.size());
  for (size_t i = 0; i < ctm.nodes.size(); ++i) {
    node_vertices[i] = shared.add_loops(node_loops[i]);
    for (const std::vector<Polygon>& piece : cell_loops[i])
      cell_vertices[i].push_back(shared.add_loops(piece));
  }
  shared.build(threads);
  // On the file's grid already, so that a forest read back has the same trapezoids (and so
  // the same colour-mesh columns) as this one.
  f.chains = shared.chains();
  forest::snap_chains(f.chains, forest::file_grid_step(f.camera.half_height, f.tolerance));
  // The patches of each node on the worker threads (each reads only the chains), appended in
  // node order.
  std::vector<forest::Patch> additive(ctm.nodes.size());
  std::vector<std::vector<forest::Patch>> cells(ctm.nodes.size());
  const bool additive_view = use != ForestUse::kRaster;  // the rasteriser reads cells alone
  parallel_for(ctm.nodes.size(), threads, [&](size_t i) {
    const CtmNode& n = ctm.nodes[i];
    const Rgb parent_escape = n.parent < 0 ? scene.background : ctm.nodes[n.parent].escape;
    const ColourSample total = [&](Vec2 p, Rgb& c) {
      ChainColour cc;
      if (!chain_colour(scene, cam, n.string, ctm.max_depth, p.x, p.y, cc)) return false;
      c = cc.total;
      return true;
    };
    const ColourSample additive_field = [&](Vec2 p, Rgb& c) {
      ChainColour cc;
      if (!chain_colour(scene, cam, n.string, ctm.max_depth, p.x, p.y, cc)) return false;
      c = cc.own + cc.escape - parent_escape;
      return true;
    };
    // Additive view: background + the sum of these over all nodes covering a point gives the
    // picture; the escape terms telescope so that a point shows its deepest node's escape.
    // A limb estimate is one sampled colour in both views (ctm_build.hpp).
    const bool field = phong && !n.estimate;
    const Rgb own_change = n.estimate ? n.estimate_change : n.own + n.escape - parent_escape;
    if (additive_view) {
      additive[i] = make_patch(uint32_t(i), node_loops[i], node_vertices[i], own_change, shared,
                               f.chains, field ? &additive_field : nullptr, &mesh, use);
    } else {  // the rasteriser reads the cells; a flat cell's colour is derived from these below
      additive[i].node = uint32_t(i);
      additive[i].colour.constant = forest::round_to_f32(to_colour(own_change));
    }
    for (size_t k = 0; k < cell_loops[i].size(); ++k)
      cells[i].push_back(make_patch(uint32_t(i), cell_loops[i][k], cell_vertices[i][k],
                                    ctm.cell_colour[i], shared, f.chains, field ? &total : nullptr,
                                    &mesh, use));
  });
  size_t cell_patches = 0;
  for (const std::vector<forest::Patch>& c : cells) cell_patches += c.size();
  f.nodes.reserve(ctm.nodes.size());
  f.additive.reserve(ctm.nodes.size());
  f.subdivision.reserve(cell_patches);
  for (size_t i = 0; i < ctm.nodes.size(); ++i) {
    const CtmNode& n = ctm.nodes[i];
    forest::Node fn;
    fn.parent = n.parent;
    fn.level = uint32_t(n.level);
    for (int s : n.string) fn.string.push_back(uint32_t(s));
    fn.own = to_colour(n.estimate ? n.estimate_change : n.own);
    if (phong && !n.estimate) {  // representative value: the colour field varies over the node
      ChainColour cc;
      const Vec2 p = n.visible.interior_point();
      if (chain_colour(scene, cam, n.string, ctm.max_depth, p.x, p.y, cc))
        fn.own = to_colour(cc.own);
    }
    f.nodes.push_back(fn);
    f.additive.push_back(std::move(additive[i]));
    for (forest::Patch& p : cells[i]) f.subdivision.push_back(std::move(p));
  }
  if (!phong) derive_flat_cell_colours(f);
  return f;
}

}  // namespace catoptric
