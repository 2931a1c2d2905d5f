// Rendering methods selectable with `render --method`. Each renders a scene to a raster, row by
// row, into a RowSink. Each method lives in its own folder (rt/, ctm/, mpa/, mzm/, spa/) and
// declares its own options there; the one table of them is
// src/methods/registry/method_registry.cpp (docs/method-writers.md).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "raster/pixel_render.hpp"
#include "scene/scene.hpp"

namespace catoptric {

// A method's own option, `--NAME VARIANT`: one of a few named variants. `render`, `accuracy`
// and the bench add and read it from the registry; the method reads RenderRequest::variant.
struct MethodOption {
  std::string name;                   // the command-line flag without its dashes: "order"
  std::vector<std::string> variants;  // the first is the default
  std::string help;                   // one line for --help
};

// What the bench sweeps for a method in its speed-against-accuracy section.
enum class MethodKnob {
  kNone,  // the default setting only
  kSpp,   // --spp: N x N samples per pixel
  kTol,   // --tol: the geometric tolerance
};

// What Table 9.1 of the thesis claims for one of its methods (the bench prints it).
struct ThesisClaim {
  std::string method;  // "modified painter's algorithm (ch. 5)"; empty: not the thesis's
  std::string time, space;
};

struct RenderRequest {
  int width = 0, height = 0;  // raster size (same aspect as the scene)
  int spp = 1;                // N x N samples per pixel, for sampling methods
  int max_depth = -1;         // -1: the scene's
  int threads = 0;
  bool progress = false;
  double tol = 0;             // geometric tolerance in image-plane units; 0: the method's default
                              // (a quarter pixel of the output)
  // ctm: its forest's limb estimates painted in their one measured colour, not blended over
  // their mirror's field (raster::RasterJob::flat_estimates; `--flat-estimates`).
  bool flat_estimates = false;
  // The chosen variants of the methods' own options, by option name; unset ones take their
  // default.
  std::map<std::string, std::string> variants;

  // The variant chosen for `option`: its default when unset; InputError when not one of them.
  const std::string& variant(const MethodOption& option) const;
};

struct RenderMethod {
  std::string name;
  std::string summary;
  void (*render)(const Scene& scene, const RenderRequest& request, RowSink& sink);
  MethodKnob knob = MethodKnob::kNone;
  std::vector<MethodOption> options;  // its own options (option names are unique in the table)
  ThesisClaim thesis;
  bool reads_flat_estimates = false;  // its rows honour RenderRequest::flat_estimates
};

// Every method, rt first (src/methods/registry/method_registry.cpp).
const std::vector<RenderMethod>& render_methods();
const RenderMethod* find_render_method(const std::string& name);

// The reference every accuracy figure is measured against: the first row (the ray tracer).
const RenderMethod& reference_method();

// Every method's own options, once each, in registry order (for the command line).
std::vector<const MethodOption*> method_options();

}  // namespace catoptric
