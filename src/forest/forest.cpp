#include "forest/forest.hpp"

namespace catoptric::forest {

std::string Forest::node_name(uint32_t node) const {
  const Node& n = nodes.at(node);
  bool single = true;
  for (uint32_t s : n.string) single = single && sphere_names.at(s).size() == 1;
  std::string out;
  for (size_t k = 0; k < n.string.size(); ++k) {
    if (!single && k > 0) out += '.';
    out += sphere_names.at(n.string[k]);
  }
  return out;
}

}  // namespace catoptric::forest
