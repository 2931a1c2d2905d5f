// Reading structure files into a Structure (src/import/structure.hpp).
#pragma once

#include <string>

#include "import/structure.hpp"

namespace catoptric::import {

// Reads `path` in the given format; a gzip-compressed file (import/gzip_input.hpp) is
// decompressed first. Every failure (missing, empty or unreadable file, bad compressed data, a
// file without atoms) throws InputError "path: reason". Only the first model and the first
// alternate location of each atom are kept.
Structure read_structure_file(const std::string& path, StructureFormat format);

// The same for text already in memory; `source` names it in messages.
Structure read_structure_text(const std::string& text, const std::string& source,
                              StructureFormat format);

}  // namespace catoptric::import
