// The structure readers against files whose atoms are known by hand, and against each other
// (the same entry as PDB and as mmCIF).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <utility>

#include "import/bonds.hpp"
#include "import/elements.hpp"
#include "import/structure_read.hpp"
#include "import_test_support.hpp"
#include "core/error.hpp"

namespace catoptric::import {
namespace {

using test::pdb_atom;

// Serine-like residue with a two-way alternate location on OG, a hydrogen, a water and CONECT.
std::string tiny_pdb() {
  return "HEADER    TEST\n" + pdb_atom(false, 1, "N", 0, "SER", 'A', 7, 0.0, 0.0, 0.0, "N") +
         pdb_atom(false, 2, "CA", 0, "SER", 'A', 7, 1.458, 0.0, 0.0, "C") +
         pdb_atom(false, 3, "OG", 'A', "SER", 'A', 7, 2.0, 1.3, 0.0, "O") +
         pdb_atom(false, 4, "OG", 'B', "SER", 'A', 7, 2.0, -1.3, 0.0, "O") +
         pdb_atom(false, 5, "HA", 0, "SER", 'A', 7, 1.8, -0.5, 0.9, "H") +
         pdb_atom(true, 6, "O", 0, "HOH", 'W', 101, 6.0, 6.0, 6.0, "O") +
         pdb_atom(true, 7, "FE", 0, "FE", 'B', 201, -5.0, 0.0, 0.0, "FE") +
         "CONECT    7    1\nEND\n";
}

TEST(ImportReaders, TinyPdbGivesTheAtomsWrittenWithTheFirstAltloc) {
  const Structure s = read_structure_text(tiny_pdb(), "tiny.pdb", StructureFormat::kPdb);
  ASSERT_EQ(s.atoms.size(), 6u);  // OG's B location dropped
  EXPECT_TRUE(s.has_residues);
  const StructureAtom& og = s.atoms[2];
  EXPECT_EQ(og.atom_name, "OG");
  EXPECT_EQ(og.atomic_number, 8);
  EXPECT_DOUBLE_EQ(og.position.y, 1.3);  // altloc A, not B's -1.3
  EXPECT_EQ(s.atoms[0].chain, "A");
  EXPECT_EQ(s.atoms[0].residue_name, "SER");
  EXPECT_EQ(s.atoms[0].residue_id, "7");
  EXPECT_EQ(s.atoms[0].seq_num, 7);
  EXPECT_TRUE(s.atoms[3].hydrogen());
  EXPECT_TRUE(s.atoms[4].water);
  EXPECT_FALSE(s.atoms[0].water);
  EXPECT_EQ(s.atoms[5].atomic_number, 26);
  // CONECT 7-1: the iron (index 5) to N (index 0); both then have their bonds given.
  ASSERT_EQ(s.file_bonds.size(), 1u);
  EXPECT_EQ(s.file_bonds[0], (Bond{0, 5}));
  EXPECT_TRUE(s.connectivity_given[0]);
  EXPECT_TRUE(s.connectivity_given[5]);
  EXPECT_FALSE(s.connectivity_given[1]);
}

TEST(ImportReaders, DistanceBondsFollowCovalentRadii) {
  const Structure s = read_structure_text(tiny_pdb(), "tiny.pdb", StructureFormat::kPdb);
  // By hand: N-CA 1.458 <= 0.71 + 0.73 + 0.45; CA-OG |(0.542, 1.3)| = 1.408 <= 0.73 + 0.66 +
  // 0.45; CA-HA |(0.342,-0.5,0.9)| = 1.085 <= 0.73 + 0.31 + 0.45; N-OG 2.385 > 1.82; N-HA
  // |(1.8,-0.5,0.9)| = 2.07 > 1.47. The water and the iron are far from all. N and Fe are in
  // CONECT, which decides between them; N-CA (CA is not in CONECT) still comes from distance.
  const std::vector<Bond> bonds = molecule_bonds(s, 0.45);
  const std::vector<Bond> expected = {{0, 1}, {0, 5}, {1, 2}, {1, 3}};
  EXPECT_EQ(bonds, expected);
  const std::vector<Bond> all = distance_bonds(s.atoms, 0.45, {});
  const std::vector<Bond> expected_all = {{0, 1}, {1, 2}, {1, 3}};
  EXPECT_EQ(all, expected_all);
  // Two atoms both named in CONECT: only the file decides, however close they are.
  std::vector<bool> given(s.atoms.size(), false);
  given[0] = given[1] = true;
  const std::vector<Bond> without = distance_bonds(s.atoms, 0.45, given);
  const std::vector<Bond> expected_without = {{1, 2}, {1, 3}};
  EXPECT_EQ(without, expected_without);
}

TEST(ImportReaders, XyzAndSdf) {
  const std::string xyz = "3\nwater\nO 0 0 0.1173\nH 0 0.7572 -0.4692\nh 0 -0.7572 -0.4692\n";
  const Structure w = read_structure_text(xyz, "w.xyz", StructureFormat::kXyz);
  ASSERT_EQ(w.atoms.size(), 3u);
  EXPECT_EQ(w.atoms[0].atomic_number, 8);
  EXPECT_EQ(w.atoms[2].atomic_number, 1);
  EXPECT_DOUBLE_EQ(w.atoms[1].position.y, 0.7572);
  EXPECT_FALSE(w.has_residues);
  EXPECT_TRUE(w.file_bonds.empty());
  const std::string sdf =
      "water\n  hand\n\n  3  2  0  0  0  0  0  0  0  0999 V2000\n"
      "    0.0000    0.0000    0.1173 O   0  0  0  0  0  0  0  0  0  0  0  0\n"
      "    0.0000    0.7572   -0.4692 H   0  0  0  0  0  0  0  0  0  0  0  0\n"
      "    0.0000   -0.7572   -0.4692 H   0  0  0  0  0  0  0  0  0  0  0  0\n"
      "  1  2  1  0\n  3  1  1  0\nM  END\n$$$$\n";
  const Structure m = read_structure_text(sdf, "w.sdf", StructureFormat::kSdf);
  ASSERT_EQ(m.atoms.size(), 3u);
  EXPECT_TRUE(m.file_bonds_complete);
  const std::vector<Bond> expected = {{0, 1}, {0, 2}};
  EXPECT_EQ(m.file_bonds, expected);
  for (size_t i = 0; i < 3; ++i) EXPECT_EQ(m.atoms[i].position, w.atoms[i].position);
}

TEST(ImportReaders, FormatFromExtension) {
  StructureFormat f;
  // Compressed (src/import/gzip_input.hpp): the extension before .gz.
  const std::pair<const char*, StructureFormat> gz[] = {{"archive/pdb1hpv.ent.gz", StructureFormat::kPdb},
                                                        {"1HPV.CIF.GZ", StructureFormat::kMmcif},
                                                        {"1hpv.pdb1.gz", StructureFormat::kPdb}};
  for (const auto& [name, want] : gz) {
    ASSERT_TRUE(format_from_path(name, f)) << name;
    EXPECT_EQ(f, want) << name;
  }
  EXPECT_FALSE(format_from_path("1hpv.gz", f));
  EXPECT_FALSE(format_from_path("1hpv.json.gz", f));
  ASSERT_TRUE(format_from_path("x/1abc.PDB", f));
  EXPECT_EQ(f, StructureFormat::kPdb);
  ASSERT_TRUE(format_from_path("1abc.pdb1", f));
  EXPECT_EQ(f, StructureFormat::kPdb);
  ASSERT_TRUE(format_from_path("a.mmcif", f));
  EXPECT_EQ(f, StructureFormat::kMmcif);
  ASSERT_TRUE(format_from_path("a.mol", f));
  EXPECT_EQ(f, StructureFormat::kSdf);
  EXPECT_FALSE(format_from_path("scene.json", f));
  EXPECT_FALSE(format_from_path("pdb", f));
}

TEST(ImportReaders, BadInputNamesTheFileAndTheReason) {
  auto message = [](const std::string& text, StructureFormat f) {
    try {
      read_structure_text(text, "bad.file", f);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(message("", StructureFormat::kPdb), "bad.file: empty file (no atoms to import)");
  EXPECT_NE(message("HEADER    NOTHING\nREMARK 1\nEND\n", StructureFormat::kPdb)
                .find("bad.file: no atoms found"),
            std::string::npos);
  EXPECT_NE(message("data_x\n_cell.length_a 'unterminated\n", StructureFormat::kMmcif)
                .find("bad.file: not a readable mmCIF file"),
            std::string::npos);
  EXPECT_NE(message("hello world\n", StructureFormat::kXyz).find("bad.file: not an XYZ file"),
            std::string::npos);
  EXPECT_NE(message("2\n\nC 0 0 0\n", StructureFormat::kXyz).find("announces 2 atoms"),
            std::string::npos);
  EXPECT_NE(message("1\n\nQq 0 0 0\n", StructureFormat::kXyz).find("unknown element \"Qq\""),
            std::string::npos);
  EXPECT_NE(message("a\nb\nc\nnot counts\n", StructureFormat::kSdf).find("not a V2000 counts line"),
            std::string::npos);
  EXPECT_THROW(read_structure_file("/nonexistent/x.pdb", StructureFormat::kPdb), InputError);
}

using test::expect_same_atoms;

TEST(ImportReaders, SamplePdbAndMmcifGiveTheSameAtoms) {
  const Structure pdb =
      read_structure_file(test::source_path("samples/3al1.pdb"), StructureFormat::kPdb);
  const Structure cif =
      read_structure_file(test::source_path("samples/3al1.cif"), StructureFormat::kMmcif);
  EXPECT_GE(pdb.atoms.size(), 300u);
  expect_same_atoms(pdb, cif);
  // The ACE caps' LINK records (PDB) and struct_conn rows (mmCIF) give the same two links.
  EXPECT_FALSE(cif.file_bonds.empty());
  for (const Bond& b : cif.file_bonds)
    EXPECT_NE(std::find(pdb.file_bonds.begin(), pdb.file_bonds.end(), b), pdb.file_bonds.end());
}

TEST(ImportReaders, PymolDataEntriesAsPdbAndAsConvertedMmcif) {
  for (const char* name : {"1tii.pdb", "il2.pdb"}) {
    const std::string path = test::pymol_data_file(name);
    if (path.empty())
      GTEST_SKIP() << "pymol-data is not installed (scripts/setup-deps.sh); CI must have it";
    const std::string dir = test::temp_dir(), cif = dir + "/entry.cif";
    const auto conv = test::run_shell("gemmi convert " + path + " " + cif);
    ASSERT_EQ(conv.exit_code, 0) << "gemmi convert (Debian package gemmi): " << conv.err;
    const Structure a = read_structure_file(path, StructureFormat::kPdb);
    const Structure b = read_structure_file(cif, StructureFormat::kMmcif);
    EXPECT_GT(a.atoms.size(), 1000u) << name;
    expect_same_atoms(a, b);
  }
}

// Atom records of the pre-1996 format carry the entry's ID code and a line serial in columns
// 73-80 ("TINY   7"), where gemmi looks for the element and the charge. Such a file reads as
// the same atoms as the file cut to 72 columns (the elements then come from the atom names),
// and the records of today's format keep their element column.
TEST(ImportReaders, PreFormat2RecordsWithIdCodeAndSerialInColumns73To80) {
  std::string legacy, cut;
  int serial = 1;
  std::istringstream lines(tiny_pdb());
  for (std::string line; std::getline(lines, line); ++serial) {
    const bool atom = line.rfind("ATOM", 0) == 0 || line.rfind("HETATM", 0) == 0;
    if (atom) line.resize(72, ' ');
    cut += line + "\n";
    if (atom) {
      char tail[16];
      std::snprintf(tail, sizeof tail, "TINY%4d", serial * 31);  // "TINY 186": 86 is no charge
      line += tail;
    }
    legacy += line + "\n";
  }
  const Structure a = read_structure_text(legacy, "legacy.pdb", StructureFormat::kPdb);
  const Structure b = read_structure_text(cut, "cut.pdb", StructureFormat::kPdb);
  ASSERT_EQ(a.atoms.size(), 6u);
  expect_same_atoms(a, b);
  EXPECT_EQ(a.atoms[0].atomic_number, 7);  // N, from its name
  // A record of today's format keeps its element column: the iron's FE.
  const Structure modern = read_structure_text(tiny_pdb(), "tiny.pdb", StructureFormat::kPdb);
  EXPECT_EQ(modern.atoms[5].atomic_number, 26);
}

// PyMOL's tutorial entry 1hpv.pdb is written so (columns 73-80 "1HPV 186"): it reads, as the
// same atoms as the file cut to 72 columns.
TEST(ImportReaders, PymolTutorialEntryOfThePreFormat2Reads) {
  const std::string path = "/usr/share/pymol/data/tut/1hpv.pdb";
  if (!test::file_exists(path)) {
    if (test::in_ci()) FAIL() << path << " is missing: install pymol-data (scripts/setup-deps.sh)";
    GTEST_SKIP() << "pymol-data is not installed (scripts/setup-deps.sh); CI must have it";
  }
  std::string cut;
  std::istringstream lines(test::read_file(path));
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("ATOM", 0) == 0 || line.rfind("HETATM", 0) == 0) line.resize(72, ' ');
    cut += line + "\n";
  }
  const Structure a = read_structure_file(path, StructureFormat::kPdb);
  const Structure b = read_structure_text(cut, "1hpv-cut.pdb", StructureFormat::kPdb);
  EXPECT_GT(a.atoms.size(), 1500u);
  expect_same_atoms(a, b);
  // A protease, its inhibitor VX-478 and water: the names give carbon, nitrogen, oxygen and
  // sulphur only (a name read from the wrong columns would give calcium for CA, and so on).
  for (const StructureAtom& atom : a.atoms)
    EXPECT_TRUE(atom.atomic_number == 6 || atom.atomic_number == 7 || atom.atomic_number == 8 ||
                atom.atomic_number == 16)
        << atom.atom_name << " read as element " << atom.atomic_number;
}

// A PDB input of structure_fuzz's corpus (its first byte, modulo 4, picks the format: 0 is
// PDB), without that byte.
std::string fuzz_regression_pdb(const std::string& name) {
  const std::string bytes = test::read_file(test::source_path("fuzz/corpus/structure_fuzz/" + name));
  EXPECT_FALSE(bytes.empty());
  EXPECT_TRUE(!bytes.empty() && uint8_t(bytes[0]) % 4 == 0) << name << ": not a PDB input";
  return bytes.empty() ? bytes : bytes.substr(1);
}

// structure_fuzz's first crash (2026-12-18): a PDB whose records end before the columns gemmi
// reads at fixed offsets (a heap over-read in its CONECT/LINK distance field, under ASan). The
// reader pads every line to 80 columns; the file must read, or be refused as bad input.
TEST(StructureFuzzRegression, ShortRecordsAreReadWithoutOverrun) {
  const std::string bytes = fuzz_regression_pdb("regress-short-record");
  try {
    const Structure s = read_structure_text(bytes, "regress-short-record", StructureFormat::kPdb);
    EXPECT_FALSE(s.atoms.empty());
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("regress-short-record"), std::string::npos) << e.what();
  }
}

// structure_fuzz's second crash: a NUL byte in a LINK record, which gemmi keeps as a C string,
// cut the line short of the distance field it reads. Any NUL is refused, in every format, with
// the line it is on.
TEST(StructureFuzzRegression, NulBytesAreRefusedWithTheirLine) {
  const std::string bytes = fuzz_regression_pdb("regress-nul-in-record");
  EXPECT_THROW(read_structure_text(bytes, "regress-nul", StructureFormat::kPdb), InputError);
  const std::string text = tiny_pdb().insert(tiny_pdb().find('\n') + 5, 1, '\0');
  for (StructureFormat f : {StructureFormat::kPdb, StructureFormat::kMmcif, StructureFormat::kXyz,
                            StructureFormat::kSdf}) {
    try {
      read_structure_text(text, "nul.txt", f);
      ADD_FAILURE() << "a NUL byte was read as " << format_name(f);
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), "nul.txt: line 2: a NUL byte: not a text file");
    }
  }
}

// structure_fuzz's third find: a DBREF2 record whose 10-digit fields overflow gemmi's int
// parser (undefined behaviour). The import hands gemmi only the records it uses, so this file
// reads like any other, or is refused as bad input.
TEST(StructureFuzzRegression, RecordsTheImportDoesNotUseAreNotParsed) {
  const std::string bytes = fuzz_regression_pdb("regress-dbref-overflow");
  try {
    read_structure_text(bytes, "regress-dbref", StructureFormat::kPdb);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("regress-dbref"), std::string::npos) << e.what();
  }
  // A valid file with such records around its atoms gives the same atoms as without them.
  const std::string plain = tiny_pdb();
  const std::string noisy = "DBREF2 1ABC A     P12345      99999999999       99999999999\n"
                            "SEQRES   1 A    1  SER\nANISOU    1  N   SER A   7 99999999999\n" + plain;
  const Structure a = read_structure_text(plain, "plain", StructureFormat::kPdb);
  const Structure b = read_structure_text(noisy, "noisy", StructureFormat::kPdb);
  ASSERT_EQ(a.atoms.size(), b.atoms.size());
  for (size_t i = 0; i < a.atoms.size(); ++i) {
    EXPECT_EQ(a.atoms[i].position, b.atoms[i].position);
    EXPECT_EQ(a.atoms[i].atom_name, b.atoms[i].atom_name);
  }
  EXPECT_EQ(a.file_bonds.size(), b.file_bonds.size());
}

// structure_fuzz's fourth find: "nan" in a coordinate column (gemmi, like strtod, reads it as a
// number), which reached the bond finder's cell grid. Refused with the atom named.
TEST(StructureFuzzRegression, NonFiniteCoordinatesAreRefusedWithTheAtom) {
  const std::string bytes = fuzz_regression_pdb("regress-nan-coordinate");
  EXPECT_THROW(read_structure_text(bytes, "regress-nan", StructureFormat::kPdb), InputError);
  const std::string pdb = "HEADER    TEST\n" + pdb_atom(false, 1, "N", 0, "SER", 'A', 7, 0.0, 0.0, 0.0, "N");
  std::string bad = pdb;
  bad.replace(bad.find("   0.000") , 8, "     nan");
  try {
    read_structure_text(bad, "nan.pdb", StructureFormat::kPdb);
    ADD_FAILURE() << "a nan coordinate was read";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "nan.pdb: atom 1 (N of SER 7 chain A): a coordinate is not a finite number");
  }
  try {
    read_structure_text("2\nwater\nO 0 0 inf\nH 0.757 0.586 0\n", "inf.xyz", StructureFormat::kXyz);
    ADD_FAILURE() << "an inf coordinate was read";
  } catch (const InputError& e) {
    // The XYZ reader's own number parser refuses it first, with the line.
    EXPECT_EQ(std::string(e.what()).rfind("inf.xyz: line 3:", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace catoptric::import
