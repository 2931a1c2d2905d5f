// `catoptric import FILE -o scene.json`: a structure file (PDB, mmCIF, XYZ, SDF/MOL) as a
// catoptric-scene/1 scene of atom balls or balls and bead strings (docs/import.md).
#include <cstdio>

#include "cli/commands.hpp"
#include "import/scene_or_structure.hpp"
#include "import/structure.hpp"
#include "io/output_file.hpp"
#include "core/error.hpp"

namespace catoptric::cli {
namespace {
struct ImportArgs {
  std::string file, out, format, style = "balls", select, reflectance, shading = "phong",
                                 background, size, view;
  import::ImportOptions opt;
  bool no_hydrogens = false, quiet = false;
};

void apply(ImportArgs& a) {
  import::ImportOptions& o = a.opt;
  if (!a.format.empty()) {
    import::StructureFormat f;
    if (!import::format_from_name(a.format, f))
      throw InputError("--format: unknown structure format \"" + a.format + "\" (" +
                       import::format_names() + ")");
    o.format = f;
  }
  o.style = a.style == "beads" ? import::MoleculeStyle::kBeads : import::MoleculeStyle::kBalls;
  o.shading = a.shading == "flat" ? Shading::kFlat : Shading::kPhong;
  o.hydrogens = !a.no_hydrogens;
  if (!a.select.empty()) o.select = import::parse_selection(a.select);
  if (!a.reflectance.empty()) import::parse_reflectance(a.reflectance, o);
  if (!a.background.empty()) o.background = import::parse_colour(a.background, "--background");
  if (!a.size.empty()) parse_size(a.size, "--size", o.width, o.height);
  if (!a.view.empty()) o.view_deg = import::parse_view(a.view);
}
}  // namespace

Action add_import(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "import", "Make a scene of atom balls from a structure file (PDB, mmCIF, XYZ, SDF/MOL)");
  auto a = std::make_shared<ImportArgs>();
  import::ImportOptions& o = a->opt;
  cmd->add_option("FILE", a->file, "Structure file: .pdb .ent .cif .mmcif .xyz .sdf .mol, or any of them gzip-compressed (.cif.gz)")
      ->required();
  cmd->add_option("-o,--output", a->out, "Scene file to write (JSON), - for stdout")->required();
  cmd->add_option("--format", a->format,
                  "Structure format, when the extension does not tell: pdb, cif, xyz, sdf, mol");
  cmd->add_option(
         "--style", a->style,
         "balls: one ball per atom; beads: balls plus each bond as a string of small beads")
      ->check(CLI::IsMember({"balls", "beads"}))
      ->capture_default_str();
  cmd->add_option("--scale", o.scale,
                  "Ball radius as a multiple of the element's van der Waals radius")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_flag("--fit-scale", o.fit_scale,
                "Shrink the scale (never grow it) until every pair of balls keeps a gap of 2% of "
                "the smaller radius");
  cmd->add_option("--bead-radius", o.bead_radius,
                  "beads: bead radius in Angstrom (default 0.28 x scale)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--bond-tolerance", o.bond_tolerance,
                  "beads: bond atoms closer than their covalent radii plus this (Angstrom), where "
                  "the file gives no bonds")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_flag("--no-hydrogens", a->no_hydrogens, "Leave out hydrogen (and deuterium) atoms");
  cmd->add_option("--select", a->select,
                  "Atoms to keep, all terms must hold: \"chain=A,B resi=10-45,60 water=no\"");
  cmd->add_option("--reflectance", a->reflectance,
                  "Mirror coefficient K, global and/or per element: 0.3 or C=0.2,O=0.5 or "
                  "0.3,S=0.6 (default 0.3)");
  cmd->add_option("--shading", a->shading,
                  "flat (colour + reflection) or phong (key and fill light)")
      ->check(CLI::IsMember({"flat", "phong"}))
      ->capture_default_str();
  cmd->add_option(
      "--background", a->background,
      "Background colour: black, white, #rrggbb or r,g,b (linear; default 0.08,0.08,0.1)");
  cmd->add_option("--size", a->size,
                  "Image size WxH (default: 800 px on the longer side, the molecule's aspect)");
  cmd->add_option(
      "--view", a->view,
      "Turn the molecule about the screen's x, y, z axes, in degrees: x,y,z (default 0,0,0)");
  cmd->add_option("--depth", o.depth, "Levels of reflection (the scene's max_depth)")
      ->check(CLI::Range(0, 16))
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", a->quiet, "No summary on stderr");
  return [a]() {
    apply(*a);
    const import::ImportedScene imported = import::import_structure(a->file, a->opt);
    OutputFile out(a->out);
    out.write(imported.json.data(), imported.json.size());
    out.commit();
    if (!a->quiet) {
      const import::MoleculeScene& m = imported.molecule;
      for (const std::string& note : m.notes)
        std::fprintf(stderr, "%s: %s\n", a->file.c_str(), note.c_str());
      std::fprintf(stderr, "%s: %d atoms", a->file.c_str(), m.atoms);
      if (a->opt.style == import::MoleculeStyle::kBeads)
        std::fprintf(stderr, ", %d bonds, %d beads", m.bonds, m.beads);
      std::fprintf(stderr, ", scale %.4g, %dx%d, depth %d -> %s\n", m.scale, m.scene.width,
                   m.scene.height, m.scene.max_depth, a->out.c_str());
    }
    return 0;
  };
}

}  // namespace catoptric::cli
