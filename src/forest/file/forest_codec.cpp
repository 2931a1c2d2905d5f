#include "forest/file/forest_codec.hpp"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/error.hpp"

namespace catoptric::forest::codec {

uint32_t crc_of(const void* data, size_t n) {
  uLong c = crc32(0L, Z_NULL, 0);
  const auto* p = static_cast<const Bytef*>(data);
  while (n > 0) {  // zlib takes uInt lengths
    const uInt chunk = uInt(std::min<size_t>(n, 1u << 30));
    c = crc32(c, p, chunk);
    p += chunk, n -= chunk;
  }
  return uint32_t(c);
}

void Out::u32(uint32_t v) {
  for (int k = 0; k < 4; ++k) b.push_back(char((v >> (8 * k)) & 255));
}
void Out::u64(uint64_t v) {
  for (int k = 0; k < 8; ++k) b.push_back(char((v >> (8 * k)) & 255));
}
void Out::f64(double v) {
  uint64_t u;
  std::memcpy(&u, &v, 8);
  u64(u);
}
void Out::f32(float v) {
  uint32_t u;
  std::memcpy(&u, &v, 4);
  u32(u);
}
void Out::var(uint64_t v) {
  while (v >= 0x80) {
    b.push_back(char((v & 0x7f) | 0x80));
    v >>= 7;
  }
  b.push_back(char(v));
}

In::In(const std::string& data, uint64_t base, std::string where)
    : d_(reinterpret_cast<const uint8_t*>(data.data())), n_(data.size()), base_(base), where_(std::move(where)) {}

void In::fail(const std::string& why) const {
  throw InputError(where_ + " at byte " + std::to_string(base_ + pos_) + ": " + why);
}
void In::need(size_t k, const char* what) const {
  if (k > left()) fail(std::string("truncated ") + what);
}
uint8_t In::u8() {
  need(1, "byte");
  return d_[pos_++];
}
uint32_t In::u32() {
  need(4, "integer");
  uint32_t v = 0;
  for (int k = 0; k < 4; ++k) v |= uint32_t(d_[pos_ + k]) << (8 * k);
  pos_ += 4;
  return v;
}
uint64_t In::u64() {
  need(8, "integer");
  uint64_t v = 0;
  for (int k = 0; k < 8; ++k) v |= uint64_t(d_[pos_ + k]) << (8 * k);
  pos_ += 8;
  return v;
}
double In::f64() {
  const size_t at = pos_;
  const uint64_t u = u64();
  double v;
  std::memcpy(&v, &u, 8);
  if (!std::isfinite(v)) {
    pos_ = at;
    fail("number is not finite");
  }
  return v;
}
float In::f32() {
  const size_t at = pos_;
  const uint32_t u = u32();
  float v;
  std::memcpy(&v, &u, 4);
  if (!std::isfinite(v)) {
    pos_ = at;
    fail("number is not finite");
  }
  return v;
}
uint64_t In::var() {
  const size_t at = pos_;
  uint64_t v = 0;
  for (int shift = 0;; shift += 7) {
    if (shift > 63) {
      pos_ = at;
      fail("varint longer than 64 bits");
    }
    const uint8_t b = u8();
    if (shift == 63 && b > 1) {
      pos_ = at;
      fail("varint longer than 64 bits");
    }
    v |= uint64_t(b & 0x7f) << shift;
    if (!(b & 0x80)) return v;
  }
}
uint64_t In::count(size_t min_bytes, const char* what) {
  const size_t at = pos_;
  const uint64_t c = var();
  if (min_bytes > 0 && c > left() / min_bytes) {
    pos_ = at;
    fail(std::string("count of ") + what + " (" + std::to_string(c) + ") exceeds the bytes left");
  }
  return c;
}
int64_t In::coordinate() {
  const size_t at = pos_;
  const int64_t v = zig();
  if (v > kMaxGridCoordinate || v < -kMaxGridCoordinate) {
    pos_ = at;
    fail("coordinate out of range");
  }
  return v;
}
Point In::delta_point(int64_t& gx, int64_t& gy, double q) {
  gx += coordinate(), gy += coordinate();
  if (gx > kMaxGridCoordinate || gx < -kMaxGridCoordinate || gy > kMaxGridCoordinate || gy < -kMaxGridCoordinate)
    fail("coordinate out of range");
  return {double(gx) * q, double(gy) * q};
}

std::string In::bytes(size_t k) {
  need(k, "bytes");
  std::string s(reinterpret_cast<const char*>(d_ + pos_), k);
  pos_ += k;
  return s;
}
void In::end() const {
  if (left() != 0) fail(std::to_string(left()) + " unexpected bytes after the data");
}

std::string deflate_payload(const std::string& raw) {
  uLongf n = compressBound(uLong(raw.size()));
  std::string z(n, '\0');
  if (compress2(reinterpret_cast<Bytef*>(z.data()), &n, reinterpret_cast<const Bytef*>(raw.data()),
                uLong(raw.size()), 9) != Z_OK)
    throw std::runtime_error("zlib compress2 failed");
  z.resize(n);
  Out o;
  o.u32(uint32_t(raw.size()));
  return o.b + z;
}

std::string inflate_payload(const std::string& wrapped, uint64_t base, const std::string& where) {
  In in(wrapped, base, where);
  const uint32_t raw = in.u32();
  const size_t zlen = in.left();
  if (raw > (1u << 30) || raw > 1032ull * zlen + 64)
    in.fail("stated length " + std::to_string(raw) + " is beyond what " + std::to_string(zlen) +
            " compressed bytes can hold");
  // One spare byte: a stream that inflates to more than stated is caught, not truncated.
  std::string out(size_t(raw) + 1, '\0');
  uLongf n = raw + 1;
  const int rc = uncompress(reinterpret_cast<Bytef*>(out.data()), &n,
                            reinterpret_cast<const Bytef*>(wrapped.data() + 4), uLong(zlen));
  if (rc != Z_OK || n != raw) in.fail("corrupt compressed data (zlib: " + std::to_string(rc) + ")");
  out.resize(raw);
  return out;
}

}  // namespace catoptric::forest::codec
