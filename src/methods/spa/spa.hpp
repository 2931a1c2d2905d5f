// `render --method spa`: the thesis's scan-plane algorithm (chapter 7) with exact visibility and
// exact area coverage.
//
// Nodes are the base spheres and their reflections, each identified by its reflection string
// (S0 first). Every node waits in a Y-bucket keyed by its top output row; when the sweep reaches
// that row the node becomes active, and only then are its children (the reflections of the other
// spheres in its S0) traced, clipped to its visible region and put in the buckets: a child
// starting in the current band is activated at once, recursively down to the maximum depth. Each
// band of rows gets, from every active node, its exact area coverage (the node's visible polygon
// through the shared area-coverage rasteriser) times the node's additive colour, and is handed to
// the RowSink as soon as it is done. Nodes whose region ends above the band are retired and their
// polygons freed, so memory follows the active set, not the image height. docs/spa.md.
#pragma once

#include <cstddef>

#include "methods/method.hpp"

namespace catoptric {

// What the sweep did. Filled in while it runs (a RowSink may look at it between bands).
struct SpaStats {
  int band_rows = 0;         // rows per band handed to the sink
  double tol = 0;            // geometric tolerance used, image-plane units
  size_t nodes_created = 0;  // nodes put in a bucket (or activated at once)
  size_t nodes_activated = 0;
  size_t nodes_retired = 0;
  size_t candidates_traced = 0;  // child reflections whose region was traced
  size_t pruned_area = 0;        // visible region under one output pixel
  size_t pruned_contribution = 0;
  size_t hidden = 0;       // traced but empty once clipped and hidden by siblings
  size_t estimates = 0;    // limb estimates made (methods/shared/limb_estimates.hpp)
  // Active: activated and not yet retired. Resident: active plus waiting in a bucket (every
  // polygon held). Vertices: polygon vertices (remaining edges for active nodes).
  size_t active_nodes = 0, resident_nodes = 0, resident_vertices = 0;
  size_t peak_active_nodes = 0, peak_resident_nodes = 0;
  size_t peak_active_vertices = 0, peak_resident_vertices = 0;
  int rows_emitted = 0;
  size_t activated_before_first_row = 0;  // nodes_activated when the first band was emitted
  int last_activation_row = -1;           // first row of the band of the last activation
  double seconds = 0, trace_seconds = 0;
};

// Method `spa` (the registry's signature).
void render_spa(const Scene& scene, const RenderRequest& request, RowSink& sink);
// The same, reporting what the sweep did.
void render_spa_stats(const Scene& scene, const RenderRequest& request, RowSink& sink,
                      SpaStats& stats);

}  // namespace catoptric
