#include "import/scene_or_structure.hpp"

#include "core/error.hpp"
#include "import/structure_read.hpp"
#include "io/output_file.hpp"

#include <utility>

namespace catoptric::import {

bool is_structure_input(const std::string& path, const std::string& format) {
  StructureFormat f;
  if (format.empty()) return path != "-" && format_from_path(path, f);
  if (format == "json" || format == "scene") return false;
  if (!format_from_name(format, f))
    throw InputError("--format: unknown format \"" + format + "\" (" + format_names() +
                     ", or json)");
  return true;
}

ImportedScene import_structure(const std::string& path, const ImportOptions& opt) {
  StructureFormat format;
  if (opt.format)
    format = *opt.format;
  else if (!format_from_path(path, format))
    throw InputError(path +
                     ": cannot tell the structure format from the extension; give --format (" +
                     format_names() + ")");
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

namespace {

// Structure formats people have that the importer does not read: named, so that such a file is
// not reported as malformed JSON.
const char* unread_structure_format(const std::string& ext) {
  static const std::pair<const char*, const char*> kUnread[] = {
      {"mol2", "Tripos MOL2"}, {"ml2", "Tripos MOL2"}, {"pqr", "PQR"},        {"pdbqt", "PDBQT"},
      {"gro", "GROMACS"},      {"mmtf", "MMTF"},       {"bcif", "BinaryCIF"}, {"cml", "CML"},
      {"mae", "Maestro"},      {"psf", "PSF"},         {"crd", "CHARMM"},     {"xtc", "XTC"}};
  for (const auto& [e, name] : kUnread)
    if (ext == e) return name;
  return nullptr;
}

}  // namespace

LoadedScene load_scene_or_structure(const std::string& path, const std::string& format) {
  if (!is_structure_input(path, format)) {
    const std::string ext = file_extension(path);  // lower case
    if (format.empty() && path != "-")
      if (const char* name = unread_structure_format(ext))
        throw InputError(path + ": " + name + " files are not read; structure formats read: " +
                         formats_read() + " (convert, e.g. `obabel in." + ext + " -O out.sdf`)");
    try {
      return load_scene_file(path);
    } catch (const InputError& e) {
      // A file that is no scene and whose extension names no format: say how it was read.
      const std::string what = e.what();
      if (format.empty() && path != "-" && ext != "json" &&
          what.find("malformed JSON at line 1, column 1") != std::string::npos)
        throw InputError(what + " (read as a scene, since " +
                         (ext.empty() ? std::string("the name has no extension")
                                      : "." + ext + " is no structure format") +
                         "; structure formats read: " + formats_read() + ", or give --format)");
      throw;
    }
  }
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
