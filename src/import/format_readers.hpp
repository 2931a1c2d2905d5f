// The per-format readers behind read_structure_text (internal to src/import). Each returns the
// atoms and the bonds the file states, or throws InputError "source: reason"; none checks for
// an empty result (read_structure_text does).
#pragma once

#include <string>

#include "import/structure.hpp"

namespace catoptric::import {

Structure read_pdb_or_mmcif(const std::string& text, const std::string& source,
                            StructureFormat format);  // through gemmi
Structure read_xyz(const std::string& text, const std::string& source);
Structure read_sdf(const std::string& text, const std::string& source);  // MDL V2000

}  // namespace catoptric::import
