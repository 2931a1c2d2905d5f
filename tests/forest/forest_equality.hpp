// One equality helper for whole forests: every field of every record (camera frame, sizes,
// tolerances, names, nodes, shared chains, both views' patches with their loops, chain
// references, trapezoids, colour fields, mesh trees and boxes, build statistics), so a round
// trip cannot drop or garble a field that no test happened to look at. Numbers are compared
// within the tolerances given (0: bit for bit); mismatches are reported with their path, the
// first 20 of them.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "forest/forest.hpp"

namespace catoptric::test {

struct ForestTolerance {
  double point = 0;        // control points, trapezoid abscissae, patch boxes
  double colour = 0;       // constant, node and corner colours, background
  double mesh_colour = 0;  // mesh-tree vertex colours (a file stores them in fixed point)
  // Whether the shared chains' storage counts: their order and direction (Forest::chains and
  // every ChainRef). A file stores chains in its own order (chain_storage_order), so a forest
  // written for the first time gets them renumbered; the curves themselves are compared anyway.
  bool chain_storage = true;
};

class ForestComparer {
 public:
  explicit ForestComparer(const ForestTolerance& tol) : tol_(tol) {}
  ~ForestComparer() {
    EXPECT_EQ(mismatches_, 0) << mismatches_ << " fields differ (first 20 above)";
  }

  void forest(const forest::Forest& a, const forest::Forest& b) {
    frame(a.camera, b.camera);
    same("image_width", a.image_width, b.image_width);
    same("image_height", a.image_height, b.image_height);
    near("tolerance", a.tolerance, b.tolerance, 0);
    near("colour_tolerance", a.colour_tolerance, b.colour_tolerance, 0);
    same("max_depth", a.max_depth, b.max_depth);
    colour("background", a.background, b.background, tol_.colour);
    same("sphere_names", a.sphere_names, b.sphere_names);
    if (same("nodes.size", a.nodes.size(), b.nodes.size()))
      for (size_t i = 0; i < a.nodes.size(); ++i) node(at("nodes", i), a.nodes[i], b.nodes[i]);
    if (tol_.chain_storage && same("chains.size", a.chains.size(), b.chains.size()))
      for (size_t i = 0; i < a.chains.size(); ++i)
        curves(at("chains", i), a.chains[i], b.chains[i]);
    patches("additive", a.additive, b.additive);
    patches("subdivision", a.subdivision, b.subdivision);
    if (same("build_stats.size", a.build_stats.size(), b.build_stats.size()))
      for (size_t i = 0; i < a.build_stats.size(); ++i)
        stats(at("build_stats", i), a.build_stats[i], b.build_stats[i]);
  }

 private:
  using Str = std::string;
  static Str at(const Str& path, size_t i) { return path + "[" + std::to_string(i) + "]"; }

  void report(const Str& path, const Str& what) {
    if (mismatches_++ < 20) ADD_FAILURE() << path << ": " << what;
  }
  template <class T>
  bool same(const Str& path, const T& a, const T& b) {
    if (a == b) return true;
    std::ostringstream m;
    if constexpr (std::is_arithmetic_v<T>)
      m << a << " vs " << b;
    else
      m << "differ";
    report(path, m.str());
    return false;
  }
  void near(const Str& path, double a, double b, double tol) {
    if (a == b || std::abs(a - b) <= tol) return;
    std::ostringstream m;
    m.precision(17);
    m << a << " vs " << b << " (tolerance " << tol << ")";
    report(path, m.str());
  }
  void colour(const Str& path, const forest::Colour& a, const forest::Colour& b, double tol) {
    near(path + ".r", a.r, b.r, tol), near(path + ".g", a.g, b.g, tol),
        near(path + ".b", a.b, b.b, tol);
  }
  void point(const Str& path, const forest::Point& a, const forest::Point& b) {
    near(path + ".x", a.x, b.x, tol_.point), near(path + ".y", a.y, b.y, tol_.point);
  }
  void curves(const Str& path, const std::vector<forest::Bezier>& a,
              const std::vector<forest::Bezier>& b) {
    if (!same(path + ".size", a.size(), b.size())) return;
    for (size_t i = 0; i < a.size(); ++i)
      for (int k = 0; k < 4; ++k)
        point(at(path, i) + ".p" + std::to_string(k), a[i].p[k], b[i].p[k]);
  }
  void refs(const Str& path, const std::vector<forest::ChainRef>& a,
            const std::vector<forest::ChainRef>& b) {
    if (!tol_.chain_storage || !same(path + ".size", a.size(), b.size())) return;
    for (size_t i = 0; i < a.size(); ++i) {
      same(at(path, i) + ".chain", a[i].chain, b[i].chain);
      same(at(path, i) + ".reversed", a[i].reversed, b[i].reversed);
    }
  }
  void frame(const forest::CameraFrame& a, const forest::CameraFrame& b) {
    same("camera.projection", int(a.projection), int(b.projection));
    for (int k = 0; k < 3; ++k) {
      near("camera.eye" + std::to_string(k), a.eye[k], b.eye[k], 0);
      near("camera.forward" + std::to_string(k), a.forward[k], b.forward[k], 0);
      near("camera.right" + std::to_string(k), a.right[k], b.right[k], 0);
      near("camera.up" + std::to_string(k), a.up[k], b.up[k], 0);
    }
    near("camera.half_width", a.half_width, b.half_width, 0);
    near("camera.half_height", a.half_height, b.half_height, 0);
  }
  void node(const Str& path, const forest::Node& a, const forest::Node& b) {
    same(path + ".parent", a.parent, b.parent);
    same(path + ".level", a.level, b.level);
    same(path + ".string", a.string, b.string);
    colour(path + ".own", a.own, b.own, tol_.colour);
  }
  void field(const Str& path, const forest::ColourField& a, const forest::ColourField& b) {
    colour(path + ".constant", a.constant, b.constant, tol_.colour);
    same(path + ".tree", a.tree, b.tree);
    if (same(path + ".tree_colours.size", a.tree_colours.size(), b.tree_colours.size()))
      for (size_t i = 0; i < a.tree_colours.size(); ++i)
        colour(at(path + ".tree_colours", i), a.tree_colours[i], b.tree_colours[i],
               tol_.mesh_colour);
    if (!same(path + ".mesh.size", a.mesh.size(), b.mesh.size())) return;
    // A tree's mesh is expanded from its vertex colours: corners carry their tolerance.
    const double corner_tol = a.tree.empty() ? tol_.colour : tol_.mesh_colour;
    for (size_t i = 0; i < a.mesh.size(); ++i)
      for (int e = 0; e < 4; ++e) {
        const Str p = at(path + ".mesh", i) + "." + std::to_string(e);
        curves(p + ".edge", {a.mesh[i].edges[e]}, {b.mesh[i].edges[e]});
        colour(p + ".corner", a.mesh[i].corners[e], b.mesh[i].corners[e], corner_tol);
      }
  }
  void patch(const Str& path, const forest::Patch& a, const forest::Patch& b) {
    same(path + ".node", a.node, b.node);
    if (same(path + ".boundary.size", a.boundary.size(), b.boundary.size()))
      for (size_t i = 0; i < a.boundary.size(); ++i) {
        curves(at(path + ".boundary", i) + ".segments", a.boundary[i].segments,
               b.boundary[i].segments);
        refs(at(path + ".boundary", i) + ".chains", a.boundary[i].chains, b.boundary[i].chains);
      }
    if (same(path + ".trapezoids.size", a.trapezoids.size(), b.trapezoids.size()))
      for (size_t i = 0; i < a.trapezoids.size(); ++i) {
        const forest::Trapezoid &s = a.trapezoids[i], &t = b.trapezoids[i];
        const Str p = at(path + ".trapezoids", i);
        near(p + ".x0", s.x0, t.x0, tol_.point), near(p + ".x1", s.x1, t.x1, tol_.point);
        curves(p + ".bottom", s.bottom, t.bottom), curves(p + ".top", s.top, t.top);
        refs(p + ".bottom_chains", s.bottom_chains, t.bottom_chains);
        refs(p + ".top_chains", s.top_chains, t.top_chains);
      }
    field(path + ".colour", a.colour, b.colour);
    near(path + ".x_min", a.x_min, b.x_min, tol_.point),
        near(path + ".x_max", a.x_max, b.x_max, tol_.point);
    near(path + ".y_min", a.y_min, b.y_min, tol_.point),
        near(path + ".y_max", a.y_max, b.y_max, tol_.point);
  }
  void patches(const Str& path, const std::vector<forest::Patch>& a,
               const std::vector<forest::Patch>& b) {
    if (same(path + ".size", a.size(), b.size()))
      for (size_t i = 0; i < a.size(); ++i) patch(at(path, i), a[i], b[i]);
  }
  void stats(const Str& path, const forest::BuildLevelStats& a, const forest::BuildLevelStats& b) {
    same(path + ".possible", a.possible, b.possible), same(path + ".traced", a.traced, b.traced);
    same(path + ".built", a.built, b.built), same(path + ".empty", a.empty, b.empty);
    same(path + ".pruned_area", a.pruned_area, b.pruned_area);
    same(path + ".pruned_contribution", a.pruned_contribution, b.pruned_contribution);
  }

  ForestTolerance tol_;
  int mismatches_ = 0;
};

// Every field of `got` equals `want`'s, within `tol`.
inline void expect_same_forest(const forest::Forest& want, const forest::Forest& got,
                               const ForestTolerance& tol = {}) {
  ForestComparer(tol).forest(want, got);
}

}  // namespace catoptric::test
