#include "methods/method.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace catoptric {

const std::string& RenderRequest::variant(const MethodOption& option) const {
  const auto it = variants.find(option.name);
  if (it == variants.end()) return option.variants.front();
  if (std::find(option.variants.begin(), option.variants.end(), it->second) ==
      option.variants.end()) {
    std::string known;
    for (const std::string& v : option.variants) known += (known.empty() ? "" : ", ") + v;
    throw InputError("--" + option.name + ": \"" + it->second + "\" is not one of " + known);
  }
  return it->second;
}

const RenderMethod* find_render_method(const std::string& name) {
  for (const RenderMethod& m : render_methods())
    if (m.name == name) return &m;
  return nullptr;
}

const RenderMethod& reference_method() { return render_methods().front(); }

std::vector<const MethodOption*> method_options() {
  std::vector<const MethodOption*> out;
  for (const RenderMethod& m : render_methods())
    for (const MethodOption& o : m.options) out.push_back(&o);
  return out;
}

}  // namespace catoptric
