// Phong shapes of the SVG driver's painter's plan: the node's exact field as gradient tiles
// (common/field_tiles.hpp) in a group masked by the shape, so the shape's boundary is anti-aliased
// once (by the mask) and the field extends under the reflections drawn over it. Limb estimates
// that lie over their mirror are painted in the mirror's group, so the mask cuts them too.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/field_tiles.hpp"
#include "common/paint_plan.hpp"
#include "common/vector_page.hpp"
#include "forest/forest.hpp"

namespace catoptric::drivers {

struct FieldStats {
  size_t tiles = 0, stops = 0;
};

// A limb estimate painted inside its mirror's masked group (append_field_shape): its piece
// (`loops`) filled with `tile`, the mirror's field over the piece with the blend applied (as
// append_blended_estimate's).
struct GroupedEstimate {
  std::string id;
  std::optional<GradientTile> tile;
  const std::vector<std::vector<forest::Bezier>>* loops = nullptr;
};

// Appends the masked group for `shape` with id `id`, filled with `tiles` (shape_field_tiles of
// the shape, field_tiles.hpp), then with `estimates` over them; the mask's outline is written
// with `flatness` and `tol` (svg_text.hpp).
void append_field_shape(std::string& s, const VectorPage& page, const PaintShape& shape,
                        const std::vector<GradientTile>& tiles, const std::string& id,
                        double flatness, double tol, std::set<std::string>& used, FieldStats& stats,
                        const std::vector<GroupedEstimate>& estimates = {});

// A limb estimate blended over its mirror's field (PaintShape::blend): `tiles` is the one tile
// of the mirror's field over the estimate's shape (shape_field_tile) with the blend applied to
// every stop (linear in the colour, so exact), or none; the path is filled with its gradient.
void append_blended_estimate(std::string& s, const VectorPage& page, const PaintShape& shape,
                             const std::vector<GradientTile>& tiles, const std::string& id,
                             double flatness, double tol, std::set<std::string>& used,
                             FieldStats& stats);

}  // namespace catoptric::drivers
