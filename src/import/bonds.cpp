#include "import/bonds.hpp"

#include <algorithm>

#include "import/cell_grid.hpp"
#include "import/elements.hpp"

namespace catoptric::import {

std::vector<Bond> distance_bonds(const std::vector<StructureAtom>& atoms, double tolerance,
                                 const std::vector<bool>& skip, double min_distance) {
  std::vector<Bond> out;
  if (atoms.size() < 2) return out;
  std::vector<Vec3> points;
  std::vector<double> cov;
  double cov_max = 0;
  for (const StructureAtom& a : atoms) {
    points.push_back(a.position);
    cov.push_back(covalent_radius(a.atomic_number));
    cov_max = std::max(cov_max, cov.back());
  }
  const CellGrid grid(points, 2 * cov_max + tolerance);
  grid.for_each_pair([&](int i, int j, double d) {
    if (!skip.empty() && skip[size_t(i)] && skip[size_t(j)]) return;
    if (atoms[size_t(i)].hydrogen() && atoms[size_t(j)].hydrogen()) return;
    if (d >= min_distance && d <= cov[size_t(i)] + cov[size_t(j)] + tolerance)
      out.push_back({i, j});
  });
  std::sort(out.begin(), out.end(),
            [](const Bond& x, const Bond& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  return out;
}

std::vector<Bond> molecule_bonds(const Structure& s, double tolerance) {
  std::vector<Bond> out = s.file_bonds;
  if (!s.file_bonds_complete) {
    const std::vector<Bond> extra = distance_bonds(s.atoms, tolerance, s.connectivity_given);
    out.insert(out.end(), extra.begin(), extra.end());
  }
  auto less = [](const Bond& x, const Bond& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; };
  std::sort(out.begin(), out.end(), less);
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace catoptric::import
