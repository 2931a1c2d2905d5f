#include "import/scene_or_structure.hpp"

#include "import/structure_read.hpp"
#include "core/error.hpp"

namespace catoptric::import {

bool is_structure_input(const std::string& path, const std::string& format) {
  StructureFormat f;
  if (format.empty()) return path != "-" && format_from_path(path, f);
  if (format == "json" || format == "scene") return false;
  if (!format_from_name(format, f))
    throw InputError("--format: unknown format \"" + format +
                     "\" (pdb, cif, xyz, sdf, mol, or json)");
  return true;
}

ImportedScene import_structure(const std::string& path, const ImportOptions& opt) {
  StructureFormat format;
  if (opt.format)
    format = *opt.format;
  else if (!format_from_path(path, format))
    throw InputError(path +
                     ": cannot tell the structure format from the extension; give --format "
                     "(pdb, cif, xyz, sdf)");
  if (path == "-")
    throw InputError("-: structure files are read from a named file, not standard input");
  const Structure structure = read_structure_file(path, format);
  ImportedScene out;
  out.molecule = build_molecule_scene(structure, opt);
  out.json = scene_to_json(out.molecule.scene);
  // Read back through the scene loader: what import writes is what validate accepts.
  out.loaded = parse_scene(out.json, path);
  return out;
}

LoadedScene load_scene_or_structure(const std::string& path, const std::string& format) {
  if (!is_structure_input(path, format)) return load_scene_file(path);
  ImportOptions opt;
  if (!format.empty()) {
    StructureFormat f;
    format_from_name(format, f);
    opt.format = f;
  }
  ImportedScene imported = import_structure(path, opt);
  for (const std::string& note : imported.molecule.notes)
    imported.loaded.warnings.push_back(path + ": " + note);
  return std::move(imported.loaded);
}

}  // namespace catoptric::import
