// What a driver reads: an in-memory forest (memory_forest_source.hpp), or a .cpf file read
// lazily by its y-index (file/forest_source_file.hpp).
#pragma once

#include <vector>

#include "forest/forest.hpp"

namespace catoptric::forest {

class ForestSource {
 public:
  virtual ~ForestSource() = default;
  // Everything but the patches' geometry may be read at once (header, nodes, names).
  virtual const Forest& header() const = 0;
  // The whole forest, loaded (vector drivers). May be expensive for huge files.
  virtual const Forest& forest() = 0;
  // The same with phong colour meshes left compact (ColourField::compact, patch_mesh()): for
  // drivers that paint fields from the shading model. A source may give the expanded forest.
  virtual const Forest& forest_compact() { return forest(); }
  // Subdivision patches meeting image-plane rows y in [y_lo, y_hi], for streaming drivers.
  virtual void subdivision_band(double y_lo, double y_hi, std::vector<Patch>& out) = 0;
};

}  // namespace catoptric::forest
