// From the CTM's regions to the forest drivers see (src/forest/forest.hpp): camera, nodes,
// the additive tree and the planar subdivision, each patch with its boundary loops and its
// curvilinear trapezoids.
#pragma once

#include "methods/ctm/ctm_build.hpp"
#include "forest/forest.hpp"

namespace catoptric {

// What the forest is for. kDrawing: every patch has its trapezoids (drivers and the rasteriser
// read them). kFile: a flat patch's trapezoids are left empty, since the file does not store
// them (a reader derives them from the boundary, src/forest/file/forest_patch_reader.cpp) and
// `catoptric build` only writes the file; a phong patch's mesh is laid on them and keeps only
// its split tree and vertex colours (what the file stores; a reader expands the mesh from
// them), and then no patch keeps its trapezoids, nor a loop with chain references its
// segments (the writer rebuilds both from the chains). The file written is the same byte for
// byte; the patches' boxes are the full geometry's. kRaster: what the
// exact rasteriser (raster/band_render.hpp) reads, the subdivision view with its boundaries
// (a phong patch without trapezoids or mesh, ColourField::exact_only: the rasteriser paints the
// node's exact field); the additive view has only its flat colours (no boundaries). The picture is
// the same pixel for pixel. kVector: as kDrawing, with each phong mesh left compact once made
// (ColourField::compact, what ForestSource::forest_compact gives the vector drivers from a file):
// the same files.
enum class ForestUse { kDrawing, kFile, kRaster, kVector };

// `threads`: worker threads for the patches (0: all cores); the forest does not depend on it.
forest::Forest ctm_to_forest(const Scene& scene, const CtmResult& ctm, int threads = 0,
                             ForestUse use = ForestUse::kDrawing);

}  // namespace catoptric
