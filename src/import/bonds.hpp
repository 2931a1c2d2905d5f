// Bonds for the beads style: what the file states, completed from distances as molecular
// viewers do (covalent radii plus a tolerance).
#pragma once

#include <vector>

#include "import/structure.hpp"

namespace catoptric::import {

// Pairs (a < b) with min_distance <= |p_a - p_b| <= covalent r_a + r_b + tolerance, never two
// hydrogens, never two atoms whose connectivity the file gives (`skip[i]` true: their bonds to
// each other are the file's; bonds to atoms it does not list, such as hydrogens missing from
// CONECT, still come from distances). Sorted.
std::vector<Bond> distance_bonds(const std::vector<StructureAtom>& atoms, double tolerance,
                                 const std::vector<bool>& skip, double min_distance = 0.4);

// The bonds to draw: the file's; unless they are complete (SDF), the distance bonds of atoms
// the file says nothing about are added. Sorted, no repeats.
std::vector<Bond> molecule_bonds(const Structure& s, double tolerance);

}  // namespace catoptric::import
