#include "import/elements.hpp"

#include <gemmi/elem.hpp>

#include <iterator>
#include <cstdint>

namespace catoptric::import {
namespace {

// Jmol's default element colours: the array argbsCpk of org/jmol/viewer/JmolConstants.java
// ("ghemical colors with a few proposed modifications"), the table Jmol publishes as
// "Jmol Colors" (jmol.sourceforge.net/jscolors). Index = atomic number, 0 = unknown (Xx).
constexpr std::uint32_t kJmolCpk[] = {
    0xFF1493,                                                                        // Xx
    0xFFFFFF, 0xD9FFFF,                                                              // H He
    0xCC80FF, 0xC2FF00, 0xFFB5B5, 0x909090, 0x3050F8, 0xFF0D0D, 0x90E050, 0xB3E3F5,  // Li-Ne
    0xAB5CF2, 0x8AFF00, 0xBFA6A6, 0xF0C8A0, 0xFF8000, 0xFFFF30, 0x1FF01F, 0x80D1E3,  // Na-Ar
    0x8F40D4, 0x3DFF00, 0xE6E6E6, 0xBFC2C7, 0xA6A6AB, 0x8A99C7, 0x9C7AC7, 0xE06633,  // K-Fe
    0xF090A0, 0x50D050, 0xC88033, 0x7D80B0, 0xC28F8F, 0x668F8F, 0xBD80E3, 0xFFA100,  // Co-Se
    0xA62929, 0x5CB8D1,                                                              // Br Kr
    0x702EB0, 0x00FF00, 0x94FFFF, 0x94E0E0, 0x73C2C9, 0x54B5B5, 0x3B9E9E, 0x248F8F,  // Rb-Ru
    0x0A7D8C, 0x006985, 0xC0C0C0, 0xFFD98F, 0xA67573, 0x668080, 0x9E63B5, 0xD47A00,  // Rh-Te
    0x940094, 0x429EB0,                                                              // I Xe
    0x57178F, 0x00C900, 0x70D4FF, 0xFFFFC7, 0xD9FFC7, 0xC7FFC7, 0xA3FFC7, 0x8FFFC7,  // Cs-Sm
    0x61FFC7, 0x45FFC7, 0x30FFC7, 0x1FFFC7, 0x00FF9C, 0x00E675, 0x00D452, 0x00BF38,  // Eu-Yb
    0x00AB24, 0x4DC2FF, 0x4DA6FF, 0x2194D6, 0x267DAB, 0x266696, 0x175487, 0xD0D0E0,  // Lu-Pt
    0xFFD123, 0xB8B8D0, 0xA6544D, 0x575961, 0x9E4FB5, 0xAB5C00, 0x754F45, 0x428296,  // Au-Rn
    0x420066, 0x007D00, 0x70ABFA, 0x00BAFF, 0x00A1FF, 0x008FFF, 0x0080FF, 0x006BFF,  // Fr-Pu
    0x545CF2, 0x785CE3, 0x8A4FE3, 0xA136D4, 0xB31FD4, 0xB31FBA, 0xB30DA6, 0xBD0D87,  // Am-No
    0xC70066, 0xCC0059, 0xD1004F, 0xD90045, 0xE00038, 0xE6002E, 0xEB0026,            // Lr-Mt
};
static_assert(std::size(kJmolCpk) == 110, "Xx and elements 1-109");
// Jmol's altArgbsCpk colour for 2H.
constexpr std::uint32_t kJmolDeuterium = 0xFFFFC0;

gemmi::El el_of(int z) {
  return z >= 0 && z <= 118 ? static_cast<gemmi::El>(z) : gemmi::El::X;
}

}  // namespace

int element_from_symbol(const std::string& symbol, bool* deuterium) {
  if (deuterium) *deuterium = false;
  if (symbol.empty() || symbol.size() > 2) return -1;
  const gemmi::El el = gemmi::find_element(symbol.c_str());
  if (el == gemmi::El::D) {
    if (deuterium) *deuterium = true;
    return 1;
  }
  if (el == gemmi::El::X && symbol != "X" && symbol != "x") return -1;
  return static_cast<int>(el);
}

std::string element_symbol(int z) {
  return gemmi::element_name(el_of(z));
}

double vdw_radius(int z) {
  return gemmi::vdw_radius(el_of(z));
}
double covalent_radius(int z) {
  return gemmi::covalent_radius(el_of(z));
}

Rgb jmol_colour(int z, bool deuterium) {
  const std::uint32_t hex = deuterium                            ? kJmolDeuterium
                            : z >= 0 && z < int(std::size(kJmolCpk)) ? kJmolCpk[z]
                                                                 : kJmolCpk[0];
  return {((hex >> 16) & 0xFF) / 255.0, ((hex >> 8) & 0xFF) / 255.0, (hex & 0xFF) / 255.0};
}

}  // namespace catoptric::import
