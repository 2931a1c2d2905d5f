#include "import/molecule_scene.hpp"

#include <cmath>
#include <cstdio>
#include <unordered_map>

#include "import/beads.hpp"
#include "import/bonds.hpp"
#include "import/elements.hpp"
#include "import/framing.hpp"
#include "import/sphere_contacts.hpp"
#include "core/error.hpp"

namespace catoptric::import {
namespace {

std::string fmt(double v, const char* f = "%.4g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// The atoms the selection and --no-hydrogens keep, with the file's bonds among them.
Structure kept_atoms(const Structure& s, const ImportOptions& opt) {
  if (opt.select.uses_residues() && !s.has_residues)
    throw InputError(s.source + ": --select chain=/resi=: a " + std::string(format_name(s.format)) +
                     " file has no chains or residues");
  Structure out = s;
  out.atoms.clear();
  out.file_bonds.clear();
  out.connectivity_given.clear();
  std::vector<int> index(s.atoms.size(), -1);
  for (size_t i = 0; i < s.atoms.size(); ++i) {
    const StructureAtom& a = s.atoms[i];
    if ((!opt.hydrogens && a.hydrogen()) || !selected(opt.select, a)) continue;
    index[i] = int(out.atoms.size());
    out.atoms.push_back(a);
    out.connectivity_given.push_back(s.connectivity_given[i]);
  }
  if (out.atoms.empty())
    throw InputError(s.source + ": no atoms left after --select/--no-hydrogens (the file has " +
                     std::to_string(s.atoms.size()) + ")");
  for (const Bond& b : s.file_bonds)
    if (index[size_t(b.a)] >= 0 && index[size_t(b.b)] >= 0)
      out.file_bonds.push_back({index[size_t(b.a)], index[size_t(b.b)]});
  return out;
}

std::string describe(const Structure& s, int i) {
  const StructureAtom& a = s.atoms[size_t(i)];
  if (!s.has_residues)
    return "atom " + std::to_string(a.serial) + " (" + element_symbol(a.atomic_number) + ")";
  return "atom " + a.atom_name + " of " + a.residue_name + " " + a.residue_id + " chain " +
         (a.chain.empty() ? "(blank)" : a.chain);
}

// The ball scale: the asked one, refused if balls touch; or with --fit-scale the largest up
// to it that keeps a 2% gap.
double choose_scale(const Structure& s, const ImportOptions& opt, std::vector<std::string>& notes) {
  std::vector<Vec3> centres;
  std::vector<double> unit;
  for (const StructureAtom& a : s.atoms) {
    centres.push_back(a.position);
    unit.push_back(vdw_radius(a.atomic_number));
  }
  const ScaleLimit fit = largest_scale(centres, unit, opt.scale, kFitGapFraction);
  if (opt.fit_scale || fit.limit.a < 0) {
    if (fit.limit.a >= 0 && fit.limit.distance <= 0)
      throw InputError(s.source + ": " + describe(s, fit.limit.a) + " and " +
                       describe(s, fit.limit.b) +
                       " are at the same position: no scale keeps them apart");
    if (fit.limit.a >= 0)
      notes.push_back("--fit-scale: scale " + fmt(fit.scale) + " (asked " + fmt(opt.scale) +
                      "), limited by " + describe(s, fit.limit.a) + " and " +
                      describe(s, fit.limit.b) + ", " + fmt(fit.limit.distance) + " A apart");
    // Just below the limit, so that rounding cannot eat the last of the gap.
    return fit.limit.a >= 0 ? fit.scale * (1 - 1e-9) : opt.scale;
  }
  const ScaleLimit touch = largest_scale(centres, unit, opt.scale, 0.0);
  if (touch.limit.a < 0) return opt.scale;  // closer than 2% but apart: legal
  const Contact& c = touch.limit;
  const double ra = opt.scale * unit[size_t(c.a)], rb = opt.scale * unit[size_t(c.b)];
  std::vector<double> radii(unit);
  for (double& r : radii) r *= opt.scale;
  const size_t pairs = find_contacts(centres, radii).size();
  throw InputError(
      s.source + ": at scale " + fmt(opt.scale) + " the balls of " + describe(s, c.a) + " and " +
      describe(s, c.b) + " " + (c.distance < ra + rb ? "intersect" : "touch") + ": distance " +
      fmt(c.distance) + " A <= radii " + fmt(ra) + " + " + fmt(rb) + " (" + std::to_string(pairs) +
      " pair" + (pairs == 1 ? "" : "s") + " in all); every scale below " + fmt(touch.scale) +
      " keeps a gap: use --scale " + fmt(std::floor(touch.scale * 1000) / 1000) +
      " or --fit-scale (" + fmt(fit.scale) + ", gaps of 2%)");
}

Sphere atom_sphere(const StructureAtom& a, bool has_residues, double scale,
                   const ImportOptions& opt) {
  // Rounded down to 1e-6 A: shorter numbers in the file, and a gap can only grow.
  const double r = std::floor(scale * vdw_radius(a.atomic_number) * 1e6) / 1e6;
  const auto k = opt.element_reflectance.find(a.atomic_number);
  Sphere sp = make_sphere(atom_label(a, has_residues), a.position, r,
                          jmol_colour(a.atomic_number, a.deuterium),
                          k != opt.element_reflectance.end() ? k->second : opt.reflectance);
  // Phong finish: ambient + diffuse x key = 1 where the key light meets the ball square on, so
  // the lit side shows the Jmol colour itself; a soft highlight, and the mirror term on top.
  sp.diffuse = 0.85;
  sp.specular = 0.35;
  sp.shininess = 40;
  return sp;
}

// Names must be unique: a repeated label gets "#2", "#3", ...
void make_names_unique(std::vector<Sphere>& spheres) {
  std::unordered_map<std::string, int> seen;
  for (Sphere& sp : spheres) {
    int& count = seen[sp.name];
    if (++count > 1) {
      std::string name;
      do name = sp.name + "#" + std::to_string(count++);
      while (seen.count(name));
      seen[name] = 1;
      sp.name = name;
    }
  }
}

// Key light from the upper left in front, a dimmer fill from the lower right: directions in
// the camera's frame, turned into the world's.
void add_lights(Scene& scene, const Framing& f) {
  auto world = [&](Vec3 v) { return normalize(v.x * f.right + v.y * f.up + v.z * f.back); };
  scene.ambient = 0.15;
  scene.lights = {{world({-0.6, 0.7, 1.0}), {1.0, 1.0, 0.97}},
                  {world({0.8, -0.3, 0.6}), {0.25, 0.25, 0.3}}};
}

}  // namespace

std::string atom_label(const StructureAtom& a, bool has_residues) {
  std::string label = has_residues ? (a.chain.empty() ? "_" : a.chain) + ":" + a.residue_name +
                                         a.residue_id + ":" + a.atom_name
                                   : (a.deuterium ? "D" : element_symbol(a.atomic_number)) +
                                         std::to_string(a.serial);
  for (char& c : label)
    if (c == '.' || c == ' ' || c == '\t') c = '_';
  return label;
}

MoleculeScene build_molecule_scene(const Structure& input, const ImportOptions& opt) {
  MoleculeScene out;
  const Structure s = kept_atoms(input, opt);
  out.scale = choose_scale(s, opt, out.notes);
  Scene& scene = out.scene;
  for (const StructureAtom& a : s.atoms)
    scene.spheres.push_back(atom_sphere(a, s.has_residues, out.scale, opt));
  out.atoms = int(s.atoms.size());
  if (opt.style == MoleculeStyle::kBeads) {
    const std::vector<Bond> bonds = molecule_bonds(s, opt.bond_tolerance);
    const double bead_r = opt.bead_radius > 0 ? opt.bead_radius : 0.28 * out.scale;
    BeadResult beads = place_beads(scene.spheres, bonds, bead_r, kFitGapFraction);
    out.bonds = int(bonds.size());
    out.beads = int(beads.beads.size());
    if (beads.dropped > 0)
      out.notes.push_back(std::to_string(beads.dropped) +
                          " bead(s) left out: too close to another ball or bead");
    if (beads.short_bonds > 0)
      out.notes.push_back(std::to_string(beads.short_bonds) +
                          " bond(s) without beads: no room between the balls");
    for (Sphere& b : beads.beads) scene.spheres.push_back(std::move(b));
  }
  make_names_unique(scene.spheres);
  std::vector<Vec3> centres;
  std::vector<double> radii;
  for (const Sphere& sp : scene.spheres) {
    centres.push_back(sp.center);
    radii.push_back(sp.radius);
  }
  const Framing f = frame_spheres(centres, radii, opt.view_deg, opt.width, opt.height);
  scene.camera = f.camera;
  scene.width = f.width;
  scene.height = f.height;
  scene.background = opt.background;
  scene.max_depth = opt.depth;
  scene.shading = opt.shading;
  add_lights(scene, f);
  return out;
}

}  // namespace catoptric::import
