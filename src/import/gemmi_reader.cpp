// PDB and mmCIF through gemmi (the only file that includes gemmi's parsers: they are heavy to
// compile). gemmi 0.5 skips PDB CONECT records, so those few lines are read here.
#include <gemmi/cif.hpp>
#include <gemmi/mmcif.hpp>
#include <gemmi/modify.hpp>
#include <gemmi/pdb.hpp>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <tuple>
#include <unordered_map>

#include "import/format_readers.hpp"
#include "core/error.hpp"

namespace catoptric::import {
namespace {

using AtomKey =
    std::tuple<std::string, std::string, std::string, std::string>;  // chain, seqid, residue, atom

AtomKey key_of(const gemmi::AtomAddress& a) {
  return {a.chain_name, a.res_id.seqid.str(), a.res_id.name, a.atom_name};
}

void add_bond(Structure& s, std::set<std::pair<int, int>>& seen, int a, int b) {
  if (a == b) return;
  if (a > b) std::swap(a, b);
  if (seen.insert({a, b}).second) s.file_bonds.push_back({a, b});
}

// CONECT: the atom serial in columns 7-11, up to four bonded serials in 12-16 ... 27-31.
void read_conect(const std::string& text, const std::unordered_map<int, int>& by_serial,
                 Structure& s, std::set<std::pair<int, int>>& seen) {
  std::istringstream lines(text);
  std::string line;
  auto serial_at = [&](size_t col, int& out) {
    if (line.size() < col + 5) return false;
    const std::string field = line.substr(col, 5);
    char* end = nullptr;
    const long v = std::strtol(field.c_str(), &end, 10);
    if (end == field.c_str()) return false;
    out = int(v);
    return true;
  };
  while (std::getline(lines, line)) {
    if (line.rfind("CONECT", 0) != 0) continue;
    int from = 0;
    if (!serial_at(6, from)) continue;
    const auto a = by_serial.find(from);
    if (a == by_serial.end()) continue;  // an atom of another model or another altloc
    for (size_t col = 11; col <= 26; col += 5) {
      int to = 0;
      if (!serial_at(col, to)) continue;
      const auto b = by_serial.find(to);
      if (b == by_serial.end()) continue;
      s.connectivity_given[a->second] = s.connectivity_given[b->second] = true;
      add_bond(s, seen, a->second, b->second);
    }
  }
}

// Columns 77-80 of an atom record as the PDB format since 1996 has them: the element (two
// letters, right-justified, or blank) and the charge (a digit and a sign, or blank). Files
// written to the older format (PyMOL's tutorial 1hpv.pdb among them) hold the entry's ID code
// and a line serial in columns 73-80 ("1HPV 186"), which gemmi would read as an element and a
// charge and refuse ("Wrong format for charge: 68"). Such records are read without columns 73-80:
// the element then comes from the atom name, as for any record whose element column is blank.
bool element_and_charge_columns(const std::string& line) {
  const auto letter_or_blank = [](char c) { return c == ' ' || std::isalpha(static_cast<unsigned char>(c)); };
  const char e0 = line[76], e1 = line[77], q0 = line[78], q1 = line[79];
  // As gemmi reads it: blank, or a digit with a sign or a blank on either side.
  const auto digit = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; };
  const auto sign = [](char c) { return c == '+' || c == '-' || c == ' '; };
  const bool charge = (q0 == ' ' && q1 == ' ') || (digit(q0) && sign(q1)) || (sign(q0) && digit(q1));
  return letter_or_blank(e0) && letter_or_blank(e1) && charge;
}

// What gemmi is given of a PDB file: the records the import uses (atoms, models, chain ends,
// links and disulfides; CRYST1 for the links' symmetry), each right-padded with spaces to 80
// columns (PDB is fixed-column: trailing blanks mean nothing). The other records (DBREF,
// SEQRES, ANISOU, REMARK, ...) are never read by the import, and gemmi's readers of them, and of
// short lines, misbehave on hostile input: structure_fuzz found a heap over-read in the LINK
// distance field of a short line and a signed overflow in DBREF2's 10-digit fields
// (fuzz/corpus/structure_fuzz/regress-*, StructureFuzzRegression.*). CONECT is read by
// read_conect, from the file as it is.
std::string records_for_gemmi(const std::string& text) {
  static const char* const kKept[] = {"ATOM  ", "HETATM", "MODEL ", "ENDMDL", "TER   ",
                                      "END   ", "LINK  ", "SSBOND", "CRYST1"};
  std::string out;
  out.reserve(text.size() + text.size() / 8);
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    size_t len = end - start;
    if (len > 0 && text[start + len - 1] == '\r') --len;
    std::string line = text.substr(start, len);
    start = end + 1;
    if (line.size() < 80) line.append(80 - line.size(), ' ');
    std::string name = line.substr(0, 6);
    for (char& c : name) c = char(std::toupper(static_cast<unsigned char>(c)));
    if (std::none_of(std::begin(kKept), std::end(kKept), [&](const char* k) { return name == k; }))
      continue;
    if ((name == "ATOM  " || name == "HETATM") && !element_and_charge_columns(line))
      line.replace(72, 8, 8, ' ');
    out += line;
    out += '\n';
  }
  return out;
}

gemmi::Structure parse(const std::string& text, const std::string& source, StructureFormat format) {
  try {
    if (format == StructureFormat::kPdb) {
      const std::string records = records_for_gemmi(text);
      return gemmi::read_pdb_from_memory(records.data(), records.size(), source);
    }
    const gemmi::cif::Document doc =
        gemmi::cif::read_memory(text.data(), text.size(), source.c_str());
    return gemmi::make_structure(doc);
  } catch (const std::exception& e) {
    std::string why = e.what();
    // gemmi's messages often start with the file name already.
    if (why.rfind(source + ":", 0) == 0) why = why.substr(source.size() + 1);
    while (!why.empty() && why.front() == ' ') why.erase(why.begin());
    throw InputError(source + ": not a readable " +
                     (format == StructureFormat::kPdb ? "PDB" : "mmCIF") + " file: " + why);
  }
}

}  // namespace

Structure read_pdb_or_mmcif(const std::string& text, const std::string& source,
                            StructureFormat format) {
  gemmi::Structure st = parse(text, source, format);
  Structure s;
  s.has_residues = true;
  if (st.models.empty()) return s;
  gemmi::Model& model = st.models.front();  // NMR ensembles: the first model only
  gemmi::remove_alternative_conformations(model);
  std::map<AtomKey, int> by_key;
  std::unordered_map<int, int> by_serial;
  for (const gemmi::Chain& chain : model.chains)
    for (const gemmi::Residue& res : chain.residues)
      for (const gemmi::Atom& atom : res.atoms) {
        StructureAtom a;
        a.deuterium = atom.element.elem == gemmi::El::D;
        a.atomic_number = atom.element.atomic_number();
        a.position = {atom.pos.x, atom.pos.y, atom.pos.z};
        a.atom_name = atom.name;
        a.residue_name = res.name;
        a.residue_id = res.seqid.str();
        a.seq_num = res.seqid.num.has_value() ? *res.seqid.num : 0;
        a.chain = chain.name;
        a.water = res.is_water();
        a.serial = atom.serial;
        const int index = int(s.atoms.size());
        by_key.emplace(AtomKey{chain.name, a.residue_id, res.name, atom.name}, index);
        if (atom.serial > 0) by_serial.emplace(atom.serial, index);
        s.atoms.push_back(std::move(a));
      }
  s.connectivity_given.assign(s.atoms.size(), false);
  std::set<std::pair<int, int>> seen;
  // struct_conn (mmCIF) and LINK/SSBOND (PDB): covalent links and disulfides; hydrogen bonds
  // and metal coordination are not drawn as bonds.
  for (const gemmi::Connection& c : st.connections) {
    if (c.type != gemmi::Connection::Covale && c.type != gemmi::Connection::Disulf) continue;
    const auto a = by_key.find(key_of(c.partner1));
    const auto b = by_key.find(key_of(c.partner2));
    if (a != by_key.end() && b != by_key.end()) add_bond(s, seen, a->second, b->second);
  }
  if (format == StructureFormat::kPdb) read_conect(text, by_serial, s, seen);
  return s;
}

}  // namespace catoptric::import
