// The beads style: each bond drawn as a string of small spheres between the two atoms' balls,
// as samples/molecule.json does.
#pragma once

#include <vector>

#include "import/structure.hpp"
#include "scene/scene.hpp"

namespace catoptric::import {

struct BeadResult {
  std::vector<Sphere> beads;  // named b<bond>_<k>, coloured like the nearer atom
  int dropped = 0;            // beads left out because they came too close to another sphere
  int short_bonds = 0;        // bonds with too little room between the balls for a bead
};

// Beads of nominal radius `bead_radius`, spaced about 3.2 radii apart, each keeping a gap of at
// least `gap_fraction` of the smaller radius to every atom ball and every other bead.
BeadResult place_beads(const std::vector<Sphere>& atoms, const std::vector<Bond>& bonds,
                       double bead_radius, double gap_fraction);

}  // namespace catoptric::import
