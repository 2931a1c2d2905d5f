// Per-element data: radii from gemmi's element table, CPK colours from Jmol's table.
#pragma once

#include <string>

#include "scene/scene.hpp"

namespace catoptric::import {

// Atomic number of an element symbol in any case ("C", "FE", "fe"); "D" is hydrogen with
// `deuterium` set. Returns -1 for a symbol that names no element ("X" is 0, unknown).
int element_from_symbol(const std::string& symbol, bool* deuterium = nullptr);
std::string element_symbol(int atomic_number);  // "C", "Fe"; "X" for 0

// gemmi's van der Waals radius (Bondi 1964, with cctbx's values where Bondi has none) and
// covalent radius (Cordero et al. 2008), in Angstrom.
double vdw_radius(int atomic_number);
double covalent_radius(int atomic_number);

// Jmol's CPK colour (docs/import.md gives the source), as 0..1 per channel.
Rgb jmol_colour(int atomic_number, bool deuterium = false);

}  // namespace catoptric::import
