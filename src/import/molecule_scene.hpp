// A Structure and ImportOptions -> a catoptric-scene/1 Scene: atom balls (and beads), colours,
// finish, lights and an automatic camera.
#pragma once

#include <string>
#include <vector>

#include "import/import_options.hpp"
#include "import/structure.hpp"
#include "scene/scene.hpp"

namespace catoptric::import {

struct MoleculeScene {
  Scene scene;
  double scale = 0;  // the ball scale used (below the asked one after --fit-scale)
  int atoms = 0, bonds = 0, beads = 0;
  std::vector<std::string> notes;  // what the user should know: fitted scale, dropped beads
};

// Throws InputError "source: reason" when no atom is left after the selection, or when balls at
// the asked scale touch (the message names the pair and the largest scale that keeps a gap).
MoleculeScene build_molecule_scene(const Structure& s, const ImportOptions& opt);

// The scene name of an atom: "A:ALA12:CA" (chain, residue name and number, atom) for PDB and
// mmCIF, "C12" (element, 1-based index) otherwise; "_" stands for a blank chain, and dots and
// spaces (which reflection strings would misread) become '_'.
std::string atom_label(const StructureAtom& a, bool has_residues);

}  // namespace catoptric::import
