#include "import/beads.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "import/sphere_contacts.hpp"

namespace catoptric::import {

BeadResult place_beads(const std::vector<Sphere>& atoms, const std::vector<Bond>& bonds,
                       double bead_radius, double gap_fraction) {
  BeadResult out;
  std::vector<Sphere> candidates;
  for (size_t k = 0; k < bonds.size(); ++k) {
    const Sphere& a = atoms[size_t(bonds[k].a)];
    const Sphere& b = atoms[size_t(bonds[k].b)];
    const Vec3 axis = b.center - a.center;
    const double d = length(axis);
    const double room = d - a.radius - b.radius;  // between the two balls' surfaces
    const int n = std::max(1, int(std::floor(room / (3.2 * bead_radius))));
    // Centres at the middles of n equal slots; a radius of 0.45 slot leaves 10% of a slot
    // between neighbours and to the balls, far more than any gap_fraction we use.
    const double slot = room / n;
    const double r = std::min(bead_radius, 0.45 * slot);
    if (room <= 0 || r < 0.5 * bead_radius) {
      ++out.short_bonds;
      continue;
    }
    for (int j = 0; j < n; ++j) {
      const double t = (a.radius + (j + 0.5) * slot) / d;
      const Sphere& nearer = t < 0.5 ? a : b;
      candidates.push_back(make_sphere("b" + std::to_string(k) + "_" + std::to_string(j),
                                       a.center + t * axis, r, nearer.color, nearer.reflectance));
      candidates.back().diffuse = nearer.diffuse;
      candidates.back().specular = nearer.specular;
      candidates.back().shininess = nearer.shininess;
    }
  }
  // Beads of different bonds can meet near a crowded atom or cross a third atom's ball: drop
  // one bead of every such pair (never an atom).
  std::vector<Vec3> centres;
  std::vector<double> radii;
  auto add = [&](const std::vector<Sphere>& list) {
    for (const Sphere& s : list) {
      centres.push_back(s.center);
      radii.push_back(s.radius);
    }
  };
  add(atoms);
  add(candidates);
  const int n_atoms = int(atoms.size());
  std::vector<bool> dropped(candidates.size(), false);
  for (const Contact& c : find_contacts(centres, radii, gap_fraction)) {
    if (c.b < n_atoms) continue;  // two atoms: checked before beads are placed
    const bool a_bead = c.a >= n_atoms;
    if (a_bead && dropped[size_t(c.a - n_atoms)]) continue;
    if (dropped[size_t(c.b - n_atoms)]) continue;
    dropped[size_t(c.b - n_atoms)] = true;
    ++out.dropped;
  }
  for (size_t i = 0; i < candidates.size(); ++i)
    if (!dropped[i]) out.beads.push_back(std::move(candidates[i]));
  return out;
}

}  // namespace catoptric::import
