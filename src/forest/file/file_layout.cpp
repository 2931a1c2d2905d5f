#include "forest/file/file_layout.hpp"

#include <algorithm>

namespace catoptric::forest::layout {

using codec::In;
using codec::Out;

void put_point(Out& o, const Quantizer& Q, const Point& p, int64_t& px, int64_t& py) {
  const int64_t x = Q.grid(p.x), y = Q.grid(p.y);
  o.zig(x - px), o.zig(y - py);
  px = x, py = y;
}

void put_refs(Out& o, const std::vector<ChainRef>& refs, int64_t& expected) {
  o.var(refs.size());
  for (const ChainRef& r : refs) {
    const int64_t d = int64_t(r.chain) - expected;
    o.var((uint64_t(d << 1) ^ uint64_t(d >> 63)) * 2 + (r.reversed ? 1 : 0));
    expected = int64_t(r.chain) + 1;
  }
}

std::vector<ChainRef> get_refs(In& in, size_t chain_count, int64_t& expected) {
  const uint64_t nref = in.count(1, "chain references");
  if (nref == 0) in.fail("empty list of chain references");
  std::vector<ChainRef> out;
  for (uint64_t k = 0; k < nref; ++k) {
    const uint64_t v = in.var();
    const uint64_t z = v >> 1;
    const int64_t step = int64_t(z >> 1) ^ -int64_t(z & 1);
    const int64_t chain = expected + step;
    if (step > int64_t(chain_count) || step < -int64_t(chain_count) || chain < 0 ||
        uint64_t(chain) >= chain_count)
      in.fail("reference to chain " + std::to_string(chain) + " of " + std::to_string(chain_count));
    out.push_back({uint32_t(chain), (v & 1) != 0});
    expected = chain + 1;
  }
  return out;
}

void put_tree_codes(Out& o, const std::vector<uint8_t>& codes) {
  o.var(codes.size());
  for (size_t k = 0; k < codes.size(); k += 4) {
    uint8_t b = 0;
    for (size_t j = 0; j < 4 && k + j < codes.size(); ++j) b |= uint8_t(codes[k + j] << (2 * j));
    o.u8(b);
  }
}

std::vector<uint8_t> get_tree_codes(In& in) {
  const uint64_t ncodes = in.count(0, "mesh tree codes");
  if (ncodes == 0 || (ncodes + 3) / 4 > in.left())
    in.fail("count of mesh tree codes exceeds the bytes left");
  std::vector<uint8_t> codes;
  for (uint64_t k = 0; k < ncodes; k += 4) {
    const uint8_t b = in.u8();
    for (uint64_t j = 0; j < 4 && k + j < ncodes; ++j) codes.push_back(uint8_t((b >> (2 * j)) & 3));
  }
  return codes;
}

void put_tree_colours(Out& o, const std::vector<Colour>& colours) {
  o.var(colours.size());
  int64_t prev[3] = {0, 0, 0};
  for (const Colour& c : colours) {
    const double v[3] = {c.r, c.g, c.b};
    for (int k = 0; k < 3; ++k) {
      const int64_t g = int64_t(std::llround(std::clamp(v[k], -1e6, 1e6) * kColourScale));
      o.zig(g - prev[k]);
      prev[k] = g;
    }
  }
}

std::vector<Colour> get_tree_colours(In& in) {
  const uint64_t ncol = in.count(3, "mesh vertex colours");
  std::vector<Colour> out;
  int64_t prev[3] = {0, 0, 0};
  for (uint64_t k = 0; k < ncol; ++k) {
    double v[3];
    for (int j = 0; j < 3; ++j) {
      prev[j] += in.coordinate();
      if (prev[j] > codec::kMaxGridCoordinate || prev[j] < -codec::kMaxGridCoordinate)
        in.fail("colour out of range");
      v[j] = double(prev[j]) / kColourScale;
    }
    out.push_back({v[0], v[1], v[2]});
  }
  return out;
}

}  // namespace catoptric::forest::layout
