// `catoptric drivers`, `catoptric info F.cpf`, `catoptric dump F.cpf`.
#include <cstdio>
#include <map>

#include "cli/commands.hpp"
#include "registry/driver_registry.hpp"
#include "forest/file/forest_file.hpp"

namespace catoptric::cli {

namespace {

std::string capability_names(unsigned caps) {
  static const std::pair<unsigned, const char*> kNames[] = {
      {drivers::kVector, "vector"},         {drivers::kCurves, "curves"},
      {drivers::kFills, "fills"},           {drivers::kPens, "pens"},
      {drivers::kRaster, "raster"},         {drivers::kStreaming, "streaming"},
      {drivers::kColourMesh, "colour-mesh"}};
  std::string out;
  for (auto [bit, name] : kNames)
    if (caps & bit) out += (out.empty() ? "" : ",") + std::string(name);
  return out.empty() ? "-" : out;
}

void print_point(const forest::Point& p) {
  std::printf(" (%.17g, %.17g)", p.x, p.y);
}

void dump_chain(const char* label, const std::vector<forest::Bezier>& segs) {
  std::printf("    %s %zu segment(s):\n", label, segs.size());
  for (const forest::Bezier& b : segs) {
    std::printf("     ");
    for (const forest::Point& p : b.p) print_point(p);
    std::printf("\n");
  }
}

void dump_patch(const forest::Forest& f, const forest::Patch& p, size_t k) {
  std::printf("  patch %zu: node %u (%s), box x [%.17g, %.17g] y [%.17g, %.17g]\n", k, p.node,
              f.node_name(p.node).c_str(), p.x_min, p.x_max, p.y_min, p.y_max);
  for (size_t i = 0; i < p.boundary.size(); ++i)
    dump_chain(("loop " + std::to_string(i)).c_str(), p.boundary[i].segments);
  for (size_t i = 0; i < p.trapezoids.size(); ++i) {
    const forest::Trapezoid& t = p.trapezoids[i];
    std::printf("    trapezoid %zu: x [%.17g, %.17g]\n", i, t.x0, t.x1);
    dump_chain("bottom", t.bottom);
    dump_chain("top", t.top);
  }
  const forest::Colour& c = p.colour.constant;
  std::printf("    colour (%.17g, %.17g, %.17g)%s\n", c.r, c.g, c.b,
              p.colour.is_constant()
                  ? ""
                  : (", Coons mesh of " + std::to_string(p.colour.mesh.size())).c_str());
  for (const forest::CoonsPatch& cp : p.colour.mesh) {
    std::printf("     coons corners");
    for (const forest::Colour& k : cp.corners) std::printf(" (%.9g, %.9g, %.9g)", k.r, k.g, k.b);
    std::printf("\n     edges");
    for (const forest::Bezier& e : cp.edges)
      for (int j = 0; j < 3; ++j) print_point(e.p[j]);
    std::printf("\n");
  }
}

}  // namespace

Action add_drivers(CLI::App& app) {
  app.add_subcommand("drivers", "List the output drivers: name, extensions, capabilities, summary");
  return []() {
    for (const drivers::DriverInfo& d : drivers::driver_registry()) {
      std::string exts = d.extensions;
      for (char& c : exts)
        if (c == ' ') c = ',';
      std::printf("%-8s %-18s %-32s %s\n", d.name, exts.c_str(),
                  capability_names(d.capabilities).c_str(), d.summary);
    }
    return 0;
  };
}

Action add_info(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "info", "Summarise a forest file: size, tolerance, nodes per level, patches");
  auto path = std::make_shared<std::string>();
  auto quick = std::make_shared<bool>(false);
  cmd->add_option("FOREST", *path, "Forest file (.cpf)")->required();
  cmd->add_flag("--quick", *quick, "Read the header and section table only; skip verifying every section, block and patch");
  return [path, quick]() {
    // Like gzip -t: the whole file is read and checked (every section's CRC, every block, the
    // structure) before anything is printed; a bad file exits 2 naming the section and offset.
    forest::ForestFileReader r(forest::file_bytes(*path), *path);
    if (!*quick) r.verify_all();
    const forest::Forest& f = r.header();
    std::printf("file: %s, %llu bytes, catoptric forest version %u\n", path->c_str(),
                (unsigned long long)r.file_size(), r.version());
    std::printf(
        "image: %ux%u, image plane %.9g x %.9g (half sizes), %s camera\n", f.image_width,
        f.image_height, f.camera.half_width, f.camera.half_height,
        f.camera.projection == forest::Projection::kPerspective ? "perspective" : "orthographic");
    std::printf("tolerance: %.3g (geometry, image-plane units), %.3g (colour)\n", f.tolerance,
                f.colour_tolerance);
    std::printf("spheres: %zu, max_depth: %u\n", f.sphere_names.size(), f.max_depth);
    std::map<uint32_t, size_t> per_level, estimates;
    for (uint32_t k = 0; k < f.nodes.size(); ++k) {
      ++per_level[f.nodes[k].level];
      if (f.is_estimate(k)) ++estimates[f.nodes[k].level];
    }
    std::printf("nodes: %zu\n", f.nodes.size());
    for (auto [level, count] : per_level) {
      std::printf("  level %u: %zu", level, count);
      if (estimates.count(level)) std::printf(", of which %zu limb estimates (docs/ctm.md)", estimates[level]);
      std::printf("\n");
    }
    if (!f.build_stats.empty()) {
      std::printf("build, per level: possible, traced, built, empty, pruned (area), pruned (contribution)\n");
      for (size_t l = 0; l < f.build_stats.size(); ++l) {
        const forest::BuildLevelStats& b = f.build_stats[l];
        std::printf("  level %zu: %llu %llu %llu %llu %llu %llu\n", l, (unsigned long long)b.possible,
                    (unsigned long long)b.traced, (unsigned long long)b.built, (unsigned long long)b.empty,
                    (unsigned long long)b.pruned_area, (unsigned long long)b.pruned_contribution);
      }
    }
    for (const forest::SectionInfo& s : r.sections()) {
      const std::string tag = s.tag;
      const uint32_t count = tag == "ADDP"   ? r.additive_count()
                             : tag == "SUBP" ? r.subdivision_count()
                                             : 0;
      std::printf("section %s: %llu bytes at %llu", s.tag, (unsigned long long)s.length,
                  (unsigned long long)s.offset);
      if (tag == "ADDP" || tag == "SUBP")
        std::printf(", %u %s patches, %.1f bytes per patch", count,
                    tag == "ADDP" ? "additive" : "subdivision",
                    count ? double(s.length) / count : 0.0);
      std::printf("\n");
    }
    return 0;
  };
}

Action add_dump(CLI::App& app) {
  auto* cmd = app.add_subcommand("dump", "Print a forest file as text: header, nodes, every patch");
  auto path = std::make_shared<std::string>();
  cmd->add_option("FOREST", *path, "Forest file (.cpf)")->required();
  return [path]() {
    const forest::Forest f = forest::read_forest_file(*path);
    std::printf(
        "image %ux%u half %.17g %.17g projection %s tolerance %.17g colour_tolerance %.17g "
        "max_depth %u\n",
        f.image_width, f.image_height, f.camera.half_width, f.camera.half_height,
        f.camera.projection == forest::Projection::kPerspective ? "perspective" : "orthographic",
        f.tolerance, f.colour_tolerance, f.max_depth);
    std::printf("background (%.17g, %.17g, %.17g)\n", f.background.r, f.background.g,
                f.background.b);
    for (size_t k = 0; k < f.sphere_names.size(); ++k)
      std::printf("sphere %zu: %s\n", k, f.sphere_names[k].c_str());
    for (size_t k = 0; k < f.nodes.size(); ++k) {
      const forest::Node& n = f.nodes[k];
      std::printf("node %zu: %s level %u parent %d own (%.17g, %.17g, %.17g)\n", k,
                  f.node_name(uint32_t(k)).c_str(), n.level, n.parent, n.own.r, n.own.g, n.own.b);
    }
    std::printf("additive: %zu patches\n", f.additive.size());
    for (size_t k = 0; k < f.additive.size(); ++k) dump_patch(f, f.additive[k], k);
    std::printf("subdivision: %zu patches\n", f.subdivision.size());
    for (size_t k = 0; k < f.subdivision.size(); ++k) dump_patch(f, f.subdivision[k], k);
    return 0;
  };
}

}  // namespace catoptric::cli
