#include "import/import_options.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <regex>
#include <sstream>

#include "import/elements.hpp"
#include "core/error.hpp"

namespace catoptric::import {
namespace {

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, sep)) parts.push_back(part);
  if (!text.empty() && text.back() == sep) parts.push_back("");
  return parts;
}

bool parse_number(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return *end == '\0' && std::isfinite(v);
}

std::vector<std::pair<int, int>> parse_ranges(const std::string& text, const std::string& term) {
  static const std::regex range(R"((-?\d{1,9})(?:-(-?\d{1,9}))?)");
  std::vector<std::pair<int, int>> out;
  for (const std::string& part : split(text, ',')) {
    std::smatch m;
    if (!std::regex_match(part, m, range))
      throw InputError("--select: \"" + term +
                       "\": expected residue numbers or ranges such as 10-45,50");
    const int lo = std::stoi(m[1]), hi = m[2].matched ? std::stoi(m[2]) : lo;
    if (hi < lo) throw InputError("--select: \"" + term + "\": range " + part + " is empty");
    out.emplace_back(lo, hi);
  }
  return out;
}

}  // namespace

Selection parse_selection(const std::string& text) {
  Selection sel;
  std::string spaced = text;
  std::replace(spaced.begin(), spaced.end(), ';', ' ');
  std::istringstream in(spaced);
  std::string term;
  while (in >> term) {
    const auto eq = term.find('=');
    const std::string key = term.substr(0, eq),
                      value = eq == std::string::npos ? "" : term.substr(eq + 1);
    if (eq == std::string::npos || value.empty())
      throw InputError("--select: \"" + term +
                       "\": expected key=value (chain=A,B  resi=10-45  water=no)");
    if (key == "chain") {
      for (const std::string& c : split(value, ','))
        if (c.empty())
          throw InputError("--select: \"" + term + "\": empty chain name");
        else
          sel.chains.push_back(c);
    } else if (key == "resi") {
      for (const auto& r : parse_ranges(value, term)) sel.residues.push_back(r);
    } else if (key == "water") {
      if (value != "yes" && value != "no")
        throw InputError("--select: \"" + term + "\": water takes yes or no");
      sel.waters = value == "yes";
    } else {
      throw InputError("--select: unknown term \"" + key + "\" (known: chain, resi, water)");
    }
  }
  return sel;
}

bool selected(const Selection& sel, const StructureAtom& atom) {
  if (!sel.waters && atom.water) return false;
  if (!sel.chains.empty() &&
      std::find(sel.chains.begin(), sel.chains.end(), atom.chain) == sel.chains.end())
    return false;
  if (!sel.residues.empty() &&
      std::none_of(sel.residues.begin(), sel.residues.end(), [&](const auto& r) {
        return atom.seq_num >= r.first && atom.seq_num <= r.second;
      }))
    return false;
  return true;
}

void parse_reflectance(const std::string& text, ImportOptions& opt) {
  auto check = [&](const std::string& part, double k) {
    if (k < 0 || k > 1) throw InputError("--reflectance: \"" + part + "\": K must be in [0, 1]");
  };
  for (const std::string& part : split(text, ',')) {
    double k = 0;
    const auto eq = part.find('=');
    if (eq == std::string::npos) {
      if (!parse_number(part, k))
        throw InputError("--reflectance: \"" + part + "\": expected a number or ELEMENT=number");
      check(part, k);
      opt.reflectance = k;
      continue;
    }
    const std::string symbol = part.substr(0, eq);
    const int z = element_from_symbol(symbol);
    if (z < 0)
      throw InputError("--reflectance: \"" + part + "\": unknown element \"" + symbol + "\"");
    if (!parse_number(part.substr(eq + 1), k))
      throw InputError("--reflectance: \"" + part + "\": expected ELEMENT=number");
    check(part, k);
    opt.element_reflectance[z] = k;
  }
}

Rgb parse_colour(const std::string& text, const std::string& option) {
  if (text == "black") return {0, 0, 0};
  if (text == "white") return {1, 1, 1};
  static const std::regex hex("#([0-9a-fA-F]{6})");
  std::smatch m;
  if (std::regex_match(text, m, hex)) {
    const unsigned long v = std::stoul(m[1], nullptr, 16);
    return {((v >> 16) & 0xFF) / 255.0, ((v >> 8) & 0xFF) / 255.0, (v & 0xFF) / 255.0};
  }
  const std::vector<std::string> parts = split(text, ',');
  Rgb c;
  if (parts.size() == 3 && parse_number(parts[0], c.x) && parse_number(parts[1], c.y) &&
      parse_number(parts[2], c.z) && c.x >= 0 && c.y >= 0 && c.z >= 0)
    return c;
  throw InputError(option + ": \"" + text +
                   "\": expected black, white, #rrggbb or three numbers >= 0 (linear r,g,b)");
}

Vec3 parse_view(const std::string& text) {
  const std::vector<std::string> parts = split(text, ',');
  Vec3 v;
  if (parts.size() == 3 && parse_number(parts[0], v.x) && parse_number(parts[1], v.y) &&
      parse_number(parts[2], v.z))
    return v;
  throw InputError("--view: \"" + text +
                   "\": expected three angles in degrees, x,y,z (such as 0,30,0)");
}

}  // namespace catoptric::import
