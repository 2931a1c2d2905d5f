// Byte-level building blocks of the .cpf format (docs/forest-format.md): little-endian fixed
// integers, LEB128 varints, zigzag, float32 colours, coordinates on the file's grid, and
// zlib-wrapped section payloads. Internal to src/forest.
#pragma once

#include <cstdint>
#include <string>

#include "forest/forest.hpp"

namespace catoptric::forest::codec {

// Largest magnitude of a stored grid coordinate: doubles hold it exactly, and q * 2^50 is far
// outside any picture, so a hostile value cannot overflow anything downstream.
inline constexpr int64_t kMaxGridCoordinate = int64_t(1) << 50;

uint32_t crc_of(const void* data, size_t n);

struct Out {
  std::string b;
  void u8(uint8_t v) { b.push_back(char(v)); }
  void u32(uint32_t v);
  void u64(uint64_t v);
  void f64(double v);
  void f32(float v);
  void var(uint64_t v);  // unsigned LEB128
  void zig(int64_t v) { var((uint64_t(v) << 1) ^ uint64_t(v >> 63)); }
  void colour32(const Colour& c) { f32(float(c.r)), f32(float(c.g)), f32(float(c.b)); }
  void colour64(const Colour& c) { f64(c.r), f64(c.g), f64(c.b); }
};

// Reads a byte string held in memory; every failure is an InputError "WHERE at byte N: why"
// with N counted from `base` (the string's offset in the file).
class In {
 public:
  In(const std::string& data, uint64_t base, std::string where);
  [[noreturn]] void fail(const std::string& why) const;
  size_t left() const { return n_ - pos_; }
  size_t pos() const { return pos_; }
  void need(size_t k, const char* what) const;
  uint8_t u8();
  uint32_t u32();
  uint64_t u64();
  double f64();   // refuses non-finite values
  float f32();    // refuses non-finite values
  uint64_t var();
  int64_t zig() {
    const uint64_t u = var();
    return int64_t(u >> 1) ^ -int64_t(u & 1);
  }
  // A varint count of items needing at least `min_bytes` each, checked against what is left.
  uint64_t count(size_t min_bytes, const char* what);
  int64_t coordinate();  // zigzag, |v| <= kMaxGridCoordinate
  // The next point of a delta chain: adds a coordinate pair to (gx, gy), which must stay within
  // kMaxGridCoordinate, and returns it in image-plane units (grid step q).
  Point delta_point(int64_t& gx, int64_t& gy, double q);
  Colour colour32() {
    const double r = f32(), g = f32();
    return {r, g, f32()};
  }
  Colour colour64() {
    const double r = f64(), g = f64();
    return {r, g, f64()};
  }
  std::string bytes(size_t k);
  void end() const;

 private:
  const uint8_t* d_;
  size_t n_, pos_ = 0;
  uint64_t base_;
  std::string where_;
};

// A zlib-wrapped payload: u32 raw length, then a zlib stream of that many bytes.
std::string deflate_payload(const std::string& raw);
// Inflates a wrapped payload, refusing lengths over 2^30 or beyond zlib's 1032:1 limit, a
// corrupt stream, or a stream that does not end exactly at the stated length.
std::string inflate_payload(const std::string& wrapped, uint64_t base, const std::string& where);

}  // namespace catoptric::forest::codec
