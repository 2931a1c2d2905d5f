// The one place the command line turns a file argument into a scene: a catoptric-scene/1 JSON
// file as it is, or a structure file (PDB, mmCIF, XYZ, SDF/MOL) imported (docs/import.md).
#pragma once

#include <string>

#include "import/import_options.hpp"
#include "import/molecule_scene.hpp"
#include "scene/scene_load.hpp"

namespace catoptric::import {

// Whether `path` is read as a structure file: `format` names a structure format ("pdb", "cif",
// "xyz", "sdf", ...), or is empty and the extension is one. "json" or "scene" force a scene.
// Throws InputError for an unknown `format`.
bool is_structure_input(const std::string& path, const std::string& format);

struct ImportedScene {
  std::string json;    // the scene as `catoptric import` writes it
  LoadedScene loaded;  // json read back through the scene loader (so validated)
  MoleculeScene molecule;
};

// Reads and imports a structure file; the format comes from opt.format or the extension.
ImportedScene import_structure(const std::string& path, const ImportOptions& opt);

// A scene file, or a structure file imported with the default ImportOptions (its notes become
// warnings). `format` as for is_structure_input.
LoadedScene load_scene_or_structure(const std::string& path, const std::string& format = "");

}  // namespace catoptric::import
