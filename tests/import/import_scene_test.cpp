// Structure -> scene: radii, colours, selection and styles as the options say, disjointness as
// the spec demands, and a scene the loader accepts.
#include <gtest/gtest.h>

#include <cmath>

#include "import/elements.hpp"
#include "import/molecule_scene.hpp"
#include "import/scene_or_structure.hpp"
#include "import/structure_read.hpp"
#include "import_test_support.hpp"
#include "scene/camera.hpp"
#include "core/error.hpp"
#include "test_support.hpp"

namespace catoptric::import {
namespace {

const std::string kPdb = test::source_path("samples/3al1.pdb");
const std::string kCif = test::source_path("samples/3al1.cif");

Structure sample() {
  return read_structure_file(kPdb, StructureFormat::kPdb);
}

// Brute force over all pairs: the smallest gap as a fraction of the smaller radius.
double smallest_relative_gap(const Scene& s) {
  double worst = INFINITY;
  for (size_t i = 0; i < s.spheres.size(); ++i)
    for (size_t j = i + 1; j < s.spheres.size(); ++j) {
      const Sphere &a = s.spheres[i], &b = s.spheres[j];
      worst = std::min(worst, (length(a.center - b.center) - a.radius - b.radius) /
                                  std::min(a.radius, b.radius));
    }
  return worst;
}

TEST(ImportScene, BallsHaveVdwRadiiTimesScaleAndJmolColours) {
  const Structure st = sample();
  ImportOptions opt;
  opt.scale = 0.3;
  opt.reflectance = 0.2;
  parse_reflectance("O=0.6", opt);
  const MoleculeScene m = build_molecule_scene(st, opt);
  ASSERT_EQ(m.scene.spheres.size(), st.atoms.size());
  for (size_t i = 0; i < st.atoms.size(); ++i) {
    const Sphere& sp = m.scene.spheres[i];
    const StructureAtom& a = st.atoms[i];
    EXPECT_EQ(sp.center, a.position);
    EXPECT_NEAR(sp.radius, 0.3 * vdw_radius(a.atomic_number), 1e-6);
    EXPECT_LE(sp.radius, 0.3 * vdw_radius(a.atomic_number));
    EXPECT_EQ(sp.reflectance, a.atomic_number == 8 ? 0.6 : 0.2);
  }
  // Hand-checked values: carbon is Jmol's #909090, oxygen #FF0D0D, nitrogen #3050F8, and the
  // van der Waals radii (Bondi) 1.70, 1.52, 1.55 A.
  EXPECT_EQ(jmol_colour(6), Rgb(0x90 / 255.0, 0x90 / 255.0, 0x90 / 255.0));
  EXPECT_EQ(jmol_colour(8), Rgb(1.0, 0x0D / 255.0, 0x0D / 255.0));
  EXPECT_EQ(jmol_colour(7), Rgb(0x30 / 255.0, 0x50 / 255.0, 0xF8 / 255.0));
  EXPECT_NEAR(vdw_radius(6), 1.70, 1e-6);
  EXPECT_NEAR(vdw_radius(8), 1.52, 1e-6);
  EXPECT_NEAR(vdw_radius(7), 1.55, 1e-6);
  EXPECT_EQ(m.scene.spheres[0].name, "A:ACE100:C");
  EXPECT_EQ(m.scene.spheres[0].color, jmol_colour(6));
}

TEST(ImportScene, PdbAndMmcifGiveTheSameSpheres) {
  for (MoleculeStyle style : {MoleculeStyle::kBalls, MoleculeStyle::kBeads}) {
    ImportOptions opt;
    opt.style = style;
    const ImportedScene a = import_structure(kPdb, opt);
    const ImportedScene b = import_structure(kCif, opt);
    const auto &sa = a.loaded.scene.spheres, &sb = b.loaded.scene.spheres;
    ASSERT_EQ(sa.size(), sb.size());
    ASSERT_GE(sa.size(), 300u);
    for (size_t i = 0; i < sa.size(); ++i) {
      EXPECT_EQ(sa[i].center, sb[i].center) << sa[i].name;
      EXPECT_EQ(sa[i].radius, sb[i].radius) << sa[i].name;
      EXPECT_EQ(sa[i].name, sb[i].name);
    }
  }
}

TEST(ImportScene, SelectionAndHydrogens) {
  const Structure st = sample();
  auto count = [&](auto keep) {
    size_t n = 0;
    for (const StructureAtom& a : st.atoms) n += keep(a) ? 1 : 0;
    return n;
  };
  ImportOptions opt;
  opt.hydrogens = false;
  opt.select = parse_selection("chain=A resi=101-105,110; water=no");
  const MoleculeScene m = build_molecule_scene(st, opt);
  const size_t expected = count([](const StructureAtom& a) {
    return !a.hydrogen() && a.chain == "A" && !a.water &&
           ((a.seq_num >= 101 && a.seq_num <= 105) || a.seq_num == 110);
  });
  ASSERT_GT(expected, 20u);
  EXPECT_EQ(m.scene.spheres.size(), expected);
  for (const Sphere& sp : m.scene.spheres) {
    EXPECT_EQ(sp.name.rfind("A:", 0), 0u) << sp.name;
    EXPECT_EQ(sp.name.find("HOH"), std::string::npos) << sp.name;
  }
  ImportOptions waters_only;
  waters_only.select = parse_selection("water=yes");
  EXPECT_EQ(build_molecule_scene(st, waters_only).scene.spheres.size(), st.atoms.size());
  EXPECT_THROW(parse_selection("chain="), InputError);
  EXPECT_THROW(parse_selection("resi=9-3"), InputError);
  EXPECT_THROW(parse_selection("colour=red"), InputError);
  ImportOptions none;
  none.select = parse_selection("chain=Z");
  EXPECT_THROW(build_molecule_scene(st, none), InputError);
}

TEST(ImportScene, TouchingBallsAreRefusedWithThePairAndFitScaleKeepsTwoPercent) {
  const Structure st = sample();
  ImportOptions opt;
  opt.scale = 0.6;  // C-H bonds of about 1 A against 0.6 x (1.7 + 1.2) = 1.74 A
  try {
    build_molecule_scene(st, opt);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(st.source + ": at scale 0.6 the balls of atom ", 0), 0u) << msg;
    EXPECT_NE(msg.find("intersect"), std::string::npos) << msg;
    EXPECT_NE(msg.find("every scale below"), std::string::npos) << msg;
  }
  opt.fit_scale = true;
  const MoleculeScene fit = build_molecule_scene(st, opt);
  EXPECT_LT(fit.scale, 0.6);
  const double gap = smallest_relative_gap(fit.scene);
  EXPECT_GE(gap, kFitGapFraction * (1 - 1e-6));
  EXPECT_LT(gap, kFitGapFraction * 1.001);  // as large as the 2% allow, not smaller
  // The default scale keeps every ball apart on this entry; --fit-scale leaves it alone.
  ImportOptions plain;
  plain.fit_scale = true;
  EXPECT_EQ(build_molecule_scene(st, plain).scale, 0.25);
}

TEST(ImportScene, BeadsAreDisjointAndFollowBonds) {
  ImportOptions opt;
  opt.style = MoleculeStyle::kBeads;
  opt.hydrogens = false;
  const Structure st = sample();
  const MoleculeScene m = build_molecule_scene(st, opt);
  // About one bond per heavy atom in peptides (chains and rings less a few ends).
  int heavy = 0;
  for (const StructureAtom& a : st.atoms) heavy += !a.hydrogen() && !a.water;
  EXPECT_GT(m.bonds, 0.85 * heavy);
  EXPECT_LT(m.bonds, 1.15 * heavy);
  EXPECT_GT(m.beads, 2 * m.bonds);
  EXPECT_EQ(m.scene.spheres.size(), size_t(m.atoms + m.beads));
  EXPECT_GE(smallest_relative_gap(m.scene), kFitGapFraction * (1 - 1e-9));
}

TEST(ImportScene, CameraSizeViewDepthAndBackgroundAreRecorded) {
  ImportOptions opt;
  opt.width = 640;
  opt.height = 480;
  opt.depth = 4;
  opt.view_deg = parse_view("0,90,0");
  opt.background = parse_colour("#ffffff", "--background");
  opt.shading = Shading::kFlat;
  const ImportedScene im = import_structure(kPdb, opt);
  const Scene& s = im.loaded.scene;
  EXPECT_EQ(s.width, 640);
  EXPECT_EQ(s.height, 480);
  EXPECT_EQ(s.max_depth, 4);
  EXPECT_EQ(s.background, Rgb(1, 1, 1));
  EXPECT_EQ(s.shading, Shading::kFlat);
  // A quarter turn about the screen's y: the new view direction is the old right (or left).
  const Scene front = import_structure(kPdb, ImportOptions{}).loaded.scene;
  const Camera a(front), b(s);
  EXPECT_NEAR(std::fabs(dot(a.right(), b.forward())), 1.0, 1e-9);
  EXPECT_NEAR(std::fabs(dot(a.up(), b.up())), 1.0, 1e-9);
  EXPECT_THROW(parse_view("1,2"), InputError);
  EXPECT_THROW(parse_colour("blue", "--background"), InputError);
  EXPECT_THROW(parse_reflectance("Xq=0.3", opt), InputError);
  EXPECT_THROW(parse_reflectance("1.5", opt), InputError);
}

TEST(ImportScene, SceneOrStructureChoosesByExtensionOrFormat) {
  EXPECT_TRUE(is_structure_input("a.pdb", ""));
  EXPECT_TRUE(is_structure_input("a.CIF", ""));
  EXPECT_FALSE(is_structure_input("a.json", ""));
  EXPECT_FALSE(is_structure_input("-", ""));
  EXPECT_TRUE(is_structure_input("a.txt", "xyz"));
  EXPECT_FALSE(is_structure_input("a.pdb", "json"));
  EXPECT_THROW(is_structure_input("a", "png"), InputError);
  const LoadedScene s = load_scene_or_structure(kPdb);
  EXPECT_EQ(s.scene.spheres.size(), sample().atoms.size());
}

// A structure file in a format the importer does not read is named as such, and a file read
// as a scene only because its extension names no format says so, instead of only "malformed
// JSON". A real scene with a bad byte keeps its own message.
TEST(ImportScene, FilesOfOtherFormatsSayHowTheyWereRead) {
  const std::string dir = catoptric::test::temp_dir();
  auto message = [](const std::string& path) {
    try {
      load_scene_or_structure(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  catoptric::test::write_file(dir + "/lig.MOL2", "@<TRIPOS>MOLECULE\nx\n");
  const std::string mol2 = message(dir + "/lig.MOL2");
  EXPECT_NE(mol2.find("lig.MOL2: Tripos MOL2 files are not read"), std::string::npos) << mol2;
  EXPECT_NE(mol2.find("SDF/MOL"), std::string::npos) << mol2;
  catoptric::test::write_file(dir + "/notes.txt", "atoms\n");
  const std::string txt = message(dir + "/notes.txt");
  EXPECT_NE(txt.find("malformed JSON at line 1, column 1"), std::string::npos) << txt;
  EXPECT_NE(txt.find("read as a scene, since .txt is no structure format"), std::string::npos) << txt;
  // Both list the formats read in the same words, every extension format_from_path takes.
  for (const std::string& m : {mol2, txt}) {
    EXPECT_NE(m.find(formats_read()), std::string::npos) << m;
    for (const char* ext : {".pdb", ".ent", ".cif", ".xyz", ".sdf", ".mol", ".sd)", ".gz"})
      EXPECT_NE(m.find(ext), std::string::npos) << ext << " in " << m;
  }
  catoptric::test::write_file(dir + "/scene.json", "{\"format\": ");
  const std::string json = message(dir + "/scene.json");
  EXPECT_EQ(json.find("read as a scene"), std::string::npos) << json;
  catoptric::test::run_shell("rm -rf '" + dir + "'");
}

}  // namespace
}  // namespace catoptric::import
