#include "import/structure_read.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "import/format_readers.hpp"
#include "import/gzip_input.hpp"
#include "core/error.hpp"

namespace catoptric::import {

bool format_from_name(const std::string& name, StructureFormat& format) {
  std::string n = name;
  std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return std::tolower(c); });
  if (n == "pdb" || n == "ent")
    format = StructureFormat::kPdb;
  else if (n == "cif" || n == "mmcif")
    format = StructureFormat::kMmcif;
  else if (n == "xyz")
    format = StructureFormat::kXyz;
  else if (n == "sdf" || n == "mol" || n == "sd")
    format = StructureFormat::kSdf;
  else
    return false;
  return true;
}

bool format_from_path(const std::string& path, StructureFormat& format) {
  const auto slash = path.find_last_of('/');
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  auto dot = base.find_last_of('.');
  if (dot == std::string::npos) return false;
  std::string ext = base.substr(dot + 1);
  // Compressed (1abc.cif.gz, pdb1abc.ent.gz): the format is the extension before .gz.
  if (ext.size() == 2 && std::tolower(static_cast<unsigned char>(ext[0])) == 'g' &&
      std::tolower(static_cast<unsigned char>(ext[1])) == 'z') {
    const std::string inner = base.substr(0, dot);
    dot = inner.find_last_of('.');
    if (dot == std::string::npos) return false;
    ext = inner.substr(dot + 1);
  }
  // Biological assemblies come as .pdb1, .pdb2, ...
  if (ext.size() > 3 && (ext.rfind("pdb", 0) == 0 || ext.rfind("PDB", 0) == 0) &&
      std::all_of(ext.begin() + 3, ext.end(), [](unsigned char c) { return std::isdigit(c); }))
    ext = "pdb";
  return format_from_name(ext, format);
}

const char* format_name(StructureFormat format) {
  switch (format) {
    case StructureFormat::kPdb:
      return "PDB";
    case StructureFormat::kMmcif:
      return "mmCIF";
    case StructureFormat::kXyz:
      return "XYZ";
    case StructureFormat::kSdf:
      return "SDF/MOL";
  }
  return "?";
}

const char* format_names() {
  return "pdb, cif, xyz, sdf, mol";
}

const char* formats_read() {
  return "PDB (.pdb, .ent, .pdb1 ...), mmCIF (.cif), XYZ (.xyz), SDF/MOL (.sdf, .mol, .sd), each "
         "also .gz";
}

Structure read_structure_text(const std::string& text, const std::string& source,
                              StructureFormat format) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError(source + ": empty file (no atoms to import)");
  // Every format read here is text. A NUL byte also cuts the lines gemmi keeps as C strings
  // short of the columns it then reads (structure_fuzz: a heap over-read in a LINK record).
  if (const size_t nul = text.find('\0'); nul != std::string::npos) {
    const auto line = 1 + std::count(text.begin(), text.begin() + nul, '\n');
    throw InputError(source + ": line " + std::to_string(line) + ": a NUL byte: not a text file");
  }
  Structure s;
  switch (format) {
    case StructureFormat::kPdb:
    case StructureFormat::kMmcif:
      s = read_pdb_or_mmcif(text, source, format);
      break;
    case StructureFormat::kXyz:
      s = read_xyz(text, source);
      break;
    case StructureFormat::kSdf:
      s = read_sdf(text, source);
      break;
  }
  if (s.atoms.empty())
    throw InputError(source + ": no atoms found (is this a " + format_name(format) + " file?)");
  // gemmi and strtod read "nan" and "inf" as numbers, and a scene needs finite positions.
  for (size_t i = 0; i < s.atoms.size(); ++i) {
    const StructureAtom& a = s.atoms[i];
    if (std::isfinite(a.position.x) && std::isfinite(a.position.y) && std::isfinite(a.position.z))
      continue;
    std::string who = "atom " + std::to_string(i + 1) + " (" + a.atom_name;
    if (!a.residue_name.empty())
      who += " of " + a.residue_name + " " + a.residue_id + " chain " + a.chain;
    throw InputError(source + ": " + who + "): a coordinate is not a finite number");
  }
  s.source = source;
  s.format = format;
  if (s.connectivity_given.size() != s.atoms.size())
    s.connectivity_given.assign(s.atoms.size(), false);
  return s;
}

Structure read_structure_file(const std::string& path, StructureFormat format) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path + ": is a directory, not a structure file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open structure file");
  std::string text;
  try {
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  } catch (const std::exception& e) {
    throw InputError(path + ": read error: " + e.what());
  }
  if (in.bad()) throw InputError(path + ": read error");
  if (is_gzip(text)) text = gunzip(text, path);
  return read_structure_text(text, path, format);
}

}  // namespace catoptric::import
