// What the .cpf writer and reader share (docs/forest-format.md): the file's constants and
// limits, the coordinate grid, and the encodings both sides must agree on bit for bit (chain
// references as steps, points as deltas, mesh-tree codes and vertex colours). Internal to
// src/forest/file.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "forest/file/forest_codec.hpp"
#include "forest/forest.hpp"

namespace catoptric::forest::layout {

inline constexpr char kMagic[8] = {'\x89', 'C', 'P', 'F', '\r', '\n', '\x1a', '\n'};
inline constexpr uint32_t kMaxSections = 16;
inline constexpr size_t kHeadBytes = 192;
inline constexpr uint32_t kMaxNameBytes = 255;
inline constexpr const char* kRequired[] = {"HEAD", "NAME", "NODE", "CHNS", "ADDP", "SUBP", "YIDX"};
// Bounds on assembled geometry: a small hostile file cannot make the reader build a huge one.
inline constexpr uint64_t kMaxSegmentsPerPatch = 1u << 22;
inline constexpr uint64_t kMaxSegmentsTotal = 1u << 26;
inline constexpr size_t kBlockPatches = 64;   // subdivision patches per compressed SUBP block
inline constexpr double kColourScale = 4096;  // fixed point of mesh-tree vertex colours (0.06/255)
inline constexpr double kMinGridStep = 1e-150, kMaxCoordinate = 1e150;  // bounds of q and of q * 2^50
inline constexpr uint32_t kMaxStatLevels = 17;
inline constexpr size_t kStatLevelBytes = 48;  // six u64 per level
// SHAD: u32 model (1 = phong), f64 ambient, u32 light count, the lights, then the spheres.
inline constexpr uint32_t kShadingPhong = 1;
inline constexpr uint32_t kMaxShadingLights = 1024;
inline constexpr size_t kShadingLightBytes = 48;  // direction, colour64
inline constexpr size_t kShadingSphereBytes =
    88;  // centre, radius, colour64, K, diffuse, specular, shininess

// Colour mesh kinds of a patch record.
enum MeshKind : uint64_t { kFlat = 0, kExplicitMesh = 1, kMeshTree = 2, kDerivedFlat = 3 };

// The coordinate grid of step q.
struct Quantizer {
  double q;
  int64_t grid(double v) const { return int64_t(std::llround(v / q)); }
  double plane(int64_t g) const { return double(g) * q; }
  Point snap(const Point& p) const { return snap_to_grid(p, q); }
  // Grid bounds holding [lo, hi] (so that plane(lo_g) <= lo and plane(hi_g) >= hi exactly).
  int64_t floor_grid(double v) const {
    int64_t g = int64_t(std::floor(v / q));
    while (plane(g) > v) --g;
    return g;
  }
  int64_t ceil_grid(double v) const {
    int64_t g = int64_t(std::ceil(v / q));
    while (plane(g) < v) ++g;
    return g;
  }
};

// A point as a zigzag delta from the previous point of its sequence (px, py: grid units).
void put_point(codec::Out& o, const Quantizer& Q, const Point& p, int64_t& px, int64_t& py);

// Chain references as steps: zig(chain - expected) * 2 + reversed, where `expected` is one past
// the chain referred to before (0 at the start of a record), so a run of consecutive chains
// costs a byte each.
void put_refs(codec::Out& o, const std::vector<ChainRef>& refs, int64_t& expected);
// Reads one list; refuses an empty list or a chain outside 0..chain_count-1.
std::vector<ChainRef> get_refs(codec::In& in, size_t chain_count, int64_t& expected);

// Mesh-tree codes (0..3), packed four to a byte, low bits first.
void put_tree_codes(codec::Out& o, const std::vector<uint8_t>& codes);
std::vector<uint8_t> get_tree_codes(codec::In& in);
// Mesh-tree vertex colours: per channel the zigzag step of colour x kColourScale from the
// previous vertex's (the first from 0).
void put_tree_colours(codec::Out& o, const std::vector<Colour>& colours);
std::vector<Colour> get_tree_colours(codec::In& in);

}  // namespace catoptric::forest::layout
