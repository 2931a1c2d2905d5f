// Shared by the import tests: small structure files written by hand, and the real PDB entries
// Debian's pymol-data ships.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "import/structure.hpp"
#include "test_support.hpp"

namespace catoptric::test {

// Two readings of one structure (PDB and the mmCIF gemmi made of it, a file and its gzip, ...)
// give the same atoms: positions, elements, names, chains and residues.
inline void expect_same_atoms(const import::Structure& a, const import::Structure& b) {
  ASSERT_EQ(a.atoms.size(), b.atoms.size());
  for (size_t i = 0; i < a.atoms.size(); ++i) {
    EXPECT_EQ(a.atoms[i].position, b.atoms[i].position) << i;
    EXPECT_EQ(a.atoms[i].atomic_number, b.atoms[i].atomic_number) << i;
    EXPECT_EQ(a.atoms[i].atom_name, b.atoms[i].atom_name) << i;
    EXPECT_EQ(a.atoms[i].chain, b.atoms[i].chain) << i;
    EXPECT_EQ(a.atoms[i].residue_id, b.atoms[i].residue_id) << i;
  }
}

// A PDB file of a real entry shipped by pymol-data, or "" (with the test skipped) where the
// package is missing and CI is not "true"; under CI=true a missing file fails the test.
inline std::string pymol_data_file(const std::string& name) {
  const std::string path = "/usr/share/pymol/test/dat/" + name;
  if (file_exists(path)) return path;
  const char* ci = std::getenv("CI");
  if (ci && std::string(ci) == "true") {
    ADD_FAILURE() << path << " is missing: install pymol-data (scripts/setup-deps.sh)";
    return "";
  }
  return "";
}

// One PDB ATOM/HETATM line in the fixed columns of the format (v3.3).
inline std::string pdb_atom(bool hetatm, int serial, const std::string& name, char altloc,
                            const std::string& res, char chain, int seq, double x, double y,
                            double z, const std::string& element) {
  char buf[100];
  std::snprintf(buf, sizeof buf,
                "%-6s%5d %-4s%c%3s %c%4d    %8.3f%8.3f%8.3f%6.2f%6.2f          %2s\n",
                hetatm ? "HETATM" : "ATOM", serial, name.c_str(), altloc == 0 ? ' ' : altloc,
                res.c_str(), chain, seq, x, y, z, 1.0, 10.0, element.c_str());
  return buf;
}

}  // namespace catoptric::test
