// Everything `catoptric import` can be told, with the defaults that render/build/accuracy use
// when they are given a structure file (docs/import.md).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "import/structure.hpp"
#include "scene/scene.hpp"

namespace catoptric::import {

enum class MoleculeStyle { kBalls, kBeads };

// --select: terms separated by spaces or ';', all of which an atom must meet (docs/import.md):
//   chain=A,B   resi=10-45,50   water=no
struct Selection {
  std::vector<std::string> chains;            // empty: every chain
  std::vector<std::pair<int, int>> residues;  // inclusive ranges of sequence numbers; empty: all
  bool waters = true;
  bool uses_residues() const { return !chains.empty() || !residues.empty(); }
};

struct ImportOptions {
  std::optional<StructureFormat> format;  // none: from the file name's extension
  MoleculeStyle style = MoleculeStyle::kBalls;
  double scale = 0.25;           // ball radius = scale x van der Waals radius
  bool fit_scale = false;        // shrink the scale until every pair keeps a 2% gap
  double bead_radius = 0.0;      // beads: Angstrom; 0 = 0.28 x scale x 1 A (0.07 A at the default)
  double bond_tolerance = 0.45;  // distance bonds: d <= covalent r1 + r2 + this (Jmol's default)
  bool hydrogens = true;
  Selection select;
  double reflectance = 0.3;
  std::map<int, double> element_reflectance;  // atomic number -> K, overrides `reflectance`
  Shading shading = Shading::kPhong;
  Rgb background{0.08, 0.08, 0.1};
  int width = 0, height = 0;  // 0 x 0: 800 px on the longer side, aspect from the molecule
  Vec3 view_deg{0, 0, 0};     // rotations of the molecule about the screen's x, y, z, in order
  int depth = 1;              // max_depth (1: the CTM builds hundreds of atoms in minutes)
};

// The gap --fit-scale keeps between neighbours, as a fraction of the smaller radius.
inline constexpr double kFitGapFraction = 0.02;

// Parsers of the option texts; each throws InputError naming the option.
Selection parse_selection(const std::string& text);                   // --select
void parse_reflectance(const std::string& text, ImportOptions& opt);  // --reflectance 0.3,O=0.5
Rgb parse_colour(const std::string& text,
                 const std::string& option);  // white, #1a1a20, 0.1,0.1,0.1
Vec3 parse_view(const std::string& text);     // --view 30,0,90

bool selected(const Selection& sel, const StructureAtom& atom);

}  // namespace catoptric::import
