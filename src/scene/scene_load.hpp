// Reading and validating scene files (shared/spec/scene-format.md, docs/scene-semantics.md).
#pragma once

#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace catoptric {

struct LoadedScene {
  Scene scene;
  // Things that are legal but probably not what the user meant, such as a phong-only field in
  // a flat scene. Each is "file: $.path: message".
  std::vector<std::string> warnings;
};

// Parses and validates. `source_name` names the file in messages. Throws InputError with a
// "source: $.json.path: reason" message on the first rule broken.
LoadedScene parse_scene(const std::string& json_text, const std::string& source_name);

// Reads the file (or standard input for "-") and calls parse_scene.
LoadedScene load_scene_file(const std::string& path);

// Serialises a scene back to the format (every field explicit). parse_scene(scene_to_json(s))
// gives s back exactly: numbers are written with 17 significant digits.
std::string scene_to_json(const Scene& scene);

}  // namespace catoptric
