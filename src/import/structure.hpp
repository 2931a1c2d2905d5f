// A molecule as read from a structure file (PDB, mmCIF, XYZ, SDF/MOL): atoms and bonds, before
// any styling. The readers fill it; the rest of src/import turns it into a scene.
#pragma once

#include <string>
#include <vector>

#include "core/vec.hpp"

namespace catoptric::import {

enum class StructureFormat { kPdb, kMmcif, kXyz, kSdf };

struct StructureAtom {
  int atomic_number = 0;  // 0: unknown element (gemmi's X); deuterium is stored as 1
  bool deuterium = false;
  Vec3 position;          // Angstrom, as in the file
  std::string atom_name;  // "CA"; for XYZ/SDF the element symbol
  // Residue and chain: empty for formats without them (XYZ, SDF).
  std::string residue_name;  // "ALA", "HOH"
  std::string residue_id;    // sequence number and insertion code: "12", "12A"
  int seq_num = 0;
  std::string chain;
  bool water = false;
  int serial = 0;  // PDB serial (for CONECT) or the 1-based index in XYZ/SDF

  bool hydrogen() const { return atomic_number == 1; }
};

struct Bond {
  int a, b;  // indices into Structure::atoms, a < b
  friend bool operator==(const Bond& x, const Bond& y) { return x.a == y.a && x.b == y.b; }
};

struct Structure {
  std::string source;  // the file, for messages
  StructureFormat format = StructureFormat::kPdb;
  bool has_residues = false;  // PDB and mmCIF: chains and residues mean something
  std::vector<StructureAtom> atoms;
  // Bonds the file states (CONECT, struct_conn, SDF bond block), normalised a < b, no repeats.
  std::vector<Bond> file_bonds;
  // Whether file_bonds is the whole connectivity (SDF/MOL) or only part of it (PDB's CONECT
  // for hetero groups, mmCIF's struct_conn links): then distances supply the rest.
  bool file_bonds_complete = false;
  // Atoms named in CONECT records: bonds between two of them are only the file's.
  std::vector<bool> connectivity_given;
};

// "pdb", "cif"/"mmcif", "xyz", "sdf"/"mol" (any case) -> format; false for anything else.
bool format_from_name(const std::string& name, StructureFormat& format);
// The format a file name implies through its extension (also .ent, .pdb1); false if none.
bool format_from_path(const std::string& path, StructureFormat& format);
const char* format_name(StructureFormat format);
// For messages, so that every one lists the same: the names --format takes ("pdb, cif, xyz,
// sdf, mol"), and the formats read with their extensions.
const char* format_names();
const char* formats_read();

}  // namespace catoptric::import
