// `catoptric contour SCENE STRING`: the image-plane contour of one reflection region as points
// and cubic Beziers (docs/contour-tracing.md).
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/commands.hpp"
#include "contour/contour_trace.hpp"
#include "io/output_file.hpp"
#include "reflect/level1.hpp"
#include "reflect/spline.hpp"
#include "scene/scene_load.hpp"
#include "core/error.hpp"

namespace catoptric::cli {

namespace {

struct ContourArgs {
  std::string scene, string, out = "-", algorithm = "trace";
  double eps = 1e-4;
};

std::string contour_json(const std::string& string, double eps,
                         const std::vector<ContourComponent>& comps) {
  // Written by hand so numbers keep 17 significant digits.
  std::ostringstream os;
  os.precision(17);
  os << "{\"string\": " << nlohmann::json(string).dump() << ", \"eps\": " << eps
     << ", \"components\": [";
  for (size_t c = 0; c < comps.size(); ++c) {
    const ContourComponent& k = comps[c];
    os << (c ? ",\n  " : "\n  ")
       << "{\"touches_parent_boundary\": " << (k.touches_parent_boundary ? "true" : "false")
       << ", \"points\": [";
    for (size_t i = 0; i < k.points.size(); ++i)
      os << (i ? ", " : "") << "[" << k.points[i].x << ", " << k.points[i].y << "]";
    os << "],\n   \"beziers\": [";
    for (size_t i = 0; i < k.beziers.size(); ++i) {
      os << (i ? ", " : "") << "[";
      for (int j = 0; j < 4; ++j)
        os << (j ? ", " : "") << "[" << k.beziers[i].p[j].x << ", " << k.beziers[i].p[j].y << "]";
      os << "]";
    }
    os << "]}";
  }
  os << (comps.empty() ? "]}\n" : "\n]}\n");
  return os.str();
}

}  // namespace

Action add_contour(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "contour",
      "Trace the image-plane contour of one reflection region: points on the true contour and a "
      "chain of cubic Beziers within --eps");
  auto a = std::make_shared<ContourArgs>();
  cmd->add_option("SCENE", a->scene, "Scene file (JSON, catoptric-scene/1), or - for stdin")
      ->required();
  cmd->add_option("STRING", a->string,
                  "Reflection string, reflected sphere first, directly seen sphere last (BA = B "
                  "seen in A); dot-separated when a sphere name is longer than one character "
                  "(Mol12.Mol3). Level = length - 1, at most 16")
      ->required();
  cmd->add_option("--eps", a->eps,
                  "Bezier tolerance as a FRACTION OF THE IMAGE HEIGHT (the image plane's 2h), "
                  "default 1e-4; the JSON's coordinates are image-plane units")
      ->capture_default_str();
  cmd->add_option("--algorithm", a->algorithm,
                  "trace (general contour tracer, any level, default), numerical (rotating "
                  "planes, thesis 4.3.2, level 1 only) or spline (reflected control points, thesis "
                  "4.3.3, level 1 only, not for reflections reaching the mirror's outline)")
      ->check(CLI::IsMember({"trace", "numerical", "spline"}))
      ->capture_default_str();
  cmd->add_option("-o,--output", a->out, "Output JSON file, - for stdout (default)");
  return [a]() {
    if (!(a->eps > 0.0) || !(a->eps < 1.0))
      throw InputError("--eps: must be in (0, 1) (a fraction of the image height), got " +
                       std::to_string(a->eps));
    const LoadedScene loaded = load_scene_file(a->scene);
    for (const std::string& w : loaded.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    const Scene& scene = loaded.scene;
    std::vector<int> string;
    try {
      string = parse_reflection_string(scene, a->string);
    } catch (const InputError& e) {
      throw InputError(a->scene + ": " + e.what());
    }
    const double image_height = 2.0 * Camera(scene).half_height();
    std::vector<ContourComponent> comps;
    if (a->algorithm == "trace") {
      const ReflectionField field(scene, string);
      ContourOptions opt;
      opt.eps = a->eps * image_height;
      const ContourResult res = trace_contours(field, opt);
      for (const std::string& d : res.diagnostics) std::fprintf(stderr, "warning: %s\n", d.c_str());
      for (const TracedContour& t : res.contours) comps.push_back(t.component);
    } else {
      // The level-1 methods of src/reflect/ (thesis 4.3.2 and 4.3.3).
      if (string.size() != 2)
        throw InputError(a->scene + ": string \"" + a->string + "\": --algorithm " + a->algorithm +
                         " handles level 1 only (two spheres); use --algorithm trace");
      const double eps = a->eps * image_height;
      if (a->algorithm == "numerical") {
        comps = level1_contour_numerical(scene, string[0], string[1], eps);
      } else {
        comps = level1_contour_spline(scene, string[0], string[1], eps);
        if (comps.empty() && !level1_contour_numerical(scene, string[0], string[1], eps).empty())
          throw InputError(a->scene + ": string \"" + a->string +
                           "\": --algorithm spline does not apply here (the reflection reaches "
                           "the mirror's outline or its shadow); use numerical or trace");
      }
    }
    OutputFile out(a->out);
    const std::string text = contour_json(a->string, a->eps, comps);
    out.write(text.data(), text.size());
    out.commit();
    return 0;
  };
}

}  // namespace catoptric::cli
