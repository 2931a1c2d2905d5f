#include <cstdlib>

#include "cli/commands.hpp"
#include "core/aspect.hpp"
#include "core/error.hpp"
#include "import/structure.hpp"
#include "methods/method.hpp"

namespace catoptric::cli {

void add_method_options(CLI::App* cmd, std::map<std::string, std::string>& variants) {
  for (const MethodOption* o : method_options()) {
    std::string& value = variants[o->name];
    value = o->variants.front();
    cmd->add_option("--" + o->name, value, o->help)
        ->check(CLI::IsMember(o->variants))
        ->capture_default_str();
  }
}

void parse_size(const std::string& text, const std::string& option, int& w, int& h) {
  const auto x = text.find_first_of("xX");
  auto parse_int = [&](const std::string& s) {
    if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos)
      throw InputError(option + ": expected WxH with positive integers, got \"" + text + "\"");
    return std::atoi(s.c_str());
  };
  if (x == std::string::npos)
    throw InputError(option + ": expected WxH, got \"" + text + "\"");
  w = parse_int(text.substr(0, x));
  h = parse_int(text.substr(x + 1));
  if (w < 1 || h < 1) throw InputError(option + ": width and height must be >= 1, got \"" + text + "\"");
}

void add_format_option(CLI::App* cmd, std::string& format) {
  cmd->add_option("--format", format,
                  std::string("Input format when the extension does not tell: json (a scene), ") +
                      import::format_names());
}

void check_aspect(int scene_w, int scene_h, int w, int h, const std::string& option) {
  const double aspect = double(scene_w) / scene_h, implied_w = width_for_aspect(h, aspect);
  if (!keeps_aspect(w, h, aspect))
    throw InputError(option + ": " + std::to_string(w) + "x" + std::to_string(h) +
                     " does not keep the scene's aspect ratio " + std::to_string(scene_w) + ":" +
                     std::to_string(scene_h) + " (a width of " + std::to_string(implied_w) +
                     " would, within one pixel)");
}

}  // namespace catoptric::cli
