#include "import/sphere_contacts.hpp"

#include <algorithm>
#include <cmath>

#include "import/cell_grid.hpp"

namespace catoptric::import {

std::vector<Contact> find_contacts(const std::vector<Vec3>& centres,
                                   const std::vector<double>& radii, double gap_fraction) {
  std::vector<Contact> out;
  if (centres.size() < 2) return out;
  const double r_max = *std::max_element(radii.begin(), radii.end());
  // No pair farther apart than 2 r_max (1 + gap_fraction) can be in contact.
  const CellGrid grid(centres, std::max(2.0 * r_max * (1.0 + gap_fraction), 1e-12));
  grid.for_each_pair([&](int i, int j, double d) {
    const double ri = radii[size_t(i)], rj = radii[size_t(j)];
    if (d - (ri + rj) <= gap_fraction * std::min(ri, rj)) out.push_back({i, j, d});
  });
  std::sort(out.begin(), out.end(),
            [](const Contact& x, const Contact& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  return out;
}

ScaleLimit largest_scale(const std::vector<Vec3>& centres, const std::vector<double>& unit_radii,
                         double scale, double gap_fraction) {
  ScaleLimit result{scale};
  std::vector<double> radii(unit_radii.size());
  for (size_t i = 0; i < radii.size(); ++i) radii[i] = scale * unit_radii[i];
  // Pairs that keep the gap at `scale` keep it at every smaller scale (the gap shrinks in
  // proportion with the radii while the distance stays), so only these can limit it.
  for (const Contact& c : find_contacts(centres, radii, gap_fraction)) {
    const double ua = unit_radii[size_t(c.a)], ub = unit_radii[size_t(c.b)];
    const double s = c.distance / (ua + ub + gap_fraction * std::min(ua, ub));
    if (s < result.scale || (s == result.scale && result.limit.a < 0)) {
      result.scale = s;
      result.limit = c;
    }
  }
  return result;
}

}  // namespace catoptric::import
