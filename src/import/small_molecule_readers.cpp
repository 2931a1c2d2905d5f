// XYZ and MDL MOL/SDF (V2000) readers: small fixed layouts, read by hand.
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>
#include <vector>

#include "import/elements.hpp"
#include "import/format_readers.hpp"
#include "core/error.hpp"

namespace catoptric::import {
namespace {

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// A whole-field integer ("  12 "), or false.
bool parse_int(const std::string& field, long& out) {
  const std::string t = trim(field);
  if (t.empty()) return false;
  char* end = nullptr;
  out = std::strtol(t.c_str(), &end, 10);
  return *end == '\0';
}

[[noreturn]] void fail_line(const std::string& source, size_t line, const std::string& why) {
  throw InputError(source + ": line " + std::to_string(line + 1) + ": " + why);
}

StructureAtom make_atom(const std::string& source, size_t line, const std::string& symbol, Vec3 p,
                        int index) {
  StructureAtom a;
  long number = 0;
  bool deuterium = false;
  int z = parse_int(symbol, number) && number >= 0 && number <= 118
              ? int(number)
              : element_from_symbol(symbol, &deuterium);
  if (z < 0) fail_line(source, line, "unknown element \"" + symbol + "\"");
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
    fail_line(source, line, "coordinates are not finite numbers");
  a.atomic_number = z;
  a.deuterium = deuterium;
  a.position = p;
  a.atom_name = deuterium ? "D" : element_symbol(z);
  a.serial = index + 1;
  return a;
}

}  // namespace

// XYZ: the atom count, a comment line, then "symbol x y z" per atom. A file of several frames
// gives the first.
Structure read_xyz(const std::string& text, const std::string& source) {
  const std::vector<std::string> lines = split_lines(text);
  size_t first = 0;
  while (first < lines.size() && trim(lines[first]).empty()) ++first;
  long count = 0;
  if (first == lines.size() || !parse_int(lines[first], count) || count < 0)
    throw InputError(source + ": not an XYZ file: the first line must be the number of atoms");
  Structure s;
  for (long k = 0; k < count; ++k) {
    const size_t ln = first + 2 + size_t(k);
    if (ln >= lines.size())
      throw InputError(source + ": the XYZ header announces " + std::to_string(count) +
                       " atoms but the file ends after " + std::to_string(k));
    std::istringstream in(lines[ln]);
    std::string symbol;
    Vec3 p;
    if (!(in >> symbol >> p.x >> p.y >> p.z)) fail_line(source, ln, "expected \"element x y z\"");
    s.atoms.push_back(make_atom(source, ln, symbol, p, int(k)));
  }
  return s;
}

// MDL MOL / SDF, V2000: three header lines, the counts line, the atom block, the bond block.
// An SDF of several molecules gives the first.
Structure read_sdf(const std::string& text, const std::string& source) {
  const std::vector<std::string> lines = split_lines(text);
  if (lines.size() < 4) throw InputError(source + ": not a MOL/SDF file: no counts line (line 4)");
  const std::string& counts = lines[3];
  if (counts.find("V3000") != std::string::npos)
    throw InputError(source + ": MOL V3000 is not supported (only V2000)");
  long n_atoms = 0, n_bonds = 0;
  if (counts.size() < 6 || !parse_int(counts.substr(0, 3), n_atoms) ||
      !parse_int(counts.substr(3, 3), n_bonds) || n_atoms < 0 || n_bonds < 0)
    throw InputError(source + ": not a MOL/SDF file: line 4 is not a V2000 counts line");
  Structure s;
  s.file_bonds_complete = true;
  for (long k = 0; k < n_atoms; ++k) {
    const size_t ln = 4 + size_t(k);
    if (ln >= lines.size()) fail_line(source, ln, "the atom block ends early");
    std::istringstream in(lines[ln]);
    std::string symbol;
    Vec3 p;
    if (!(in >> p.x >> p.y >> p.z >> symbol)) fail_line(source, ln, "expected \"x y z element\"");
    s.atoms.push_back(make_atom(source, ln, symbol, p, int(k)));
  }
  std::set<std::pair<int, int>> seen;
  for (long k = 0; k < n_bonds; ++k) {
    const size_t ln = 4 + size_t(n_atoms + k);
    if (ln >= lines.size()) fail_line(source, ln, "the bond block ends early");
    long a = 0, b = 0;
    // Fixed columns: atom numbers of 100 and more run together ("100101").
    if (lines[ln].size() < 6 || !parse_int(lines[ln].substr(0, 3), a) ||
        !parse_int(lines[ln].substr(3, 3), b))
      fail_line(source, ln, "expected a bond line \"aaabbbttt\"");
    if (a < 1 || b < 1 || a > n_atoms || b > n_atoms || a == b)
      fail_line(source, ln,
                "bond between atoms " + std::to_string(a) + " and " + std::to_string(b) + " of " +
                    std::to_string(n_atoms));
    int i = int(a - 1), j = int(b - 1);
    if (i > j) std::swap(i, j);
    if (seen.insert({i, j}).second) s.file_bonds.push_back({i, j});
  }
  s.connectivity_given.assign(s.atoms.size(), true);
  return s;
}

}  // namespace catoptric::import
