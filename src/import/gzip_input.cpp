#include "import/gzip_input.hpp"

#include <zlib.h>

#include <algorithm>
#include <climits>

#include "core/error.hpp"

namespace catoptric::import {

bool is_gzip(const std::string& bytes) {
  return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f &&
         static_cast<unsigned char>(bytes[1]) == 0x8b;
}

std::string gunzip(const std::string& bytes, const std::string& source, size_t most) {
  const auto fail = [&](const std::string& why, size_t at) {
    throw InputError(source + ": not a readable gzip file: " + why + " (compressed byte " +
                     std::to_string(at) + ")");
  };
  std::string out;
  size_t pos = 0;
  char buf[1 << 16];
  while (pos < bytes.size()) {
    // Each member starts with the magic; anything else after the first member is not gzip
    // (gzip(1) itself warns of "trailing garbage" and ignores it; here it is refused, since a
    // structure file cut or overwritten there is not the file its author wrote).
    if (!is_gzip(bytes.substr(pos, 2)))
      fail(pos == 0 ? "no gzip header" : "bytes after the last member", pos);
    z_stream z{};
    if (inflateInit2(&z, 16 + MAX_WBITS) != Z_OK)
      throw std::runtime_error("zlib inflateInit2 failed");
    int rc = Z_OK;
    while (rc != Z_STREAM_END) {
      const size_t left = bytes.size() - pos;
      z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data() + pos));
      z.avail_in = uInt(std::min<size_t>(left, UINT_MAX));
      z.next_out = reinterpret_cast<Bytef*>(buf);
      z.avail_out = sizeof buf;
      rc = inflate(&z, Z_NO_FLUSH);
      const size_t used = size_t(z.next_in - reinterpret_cast<const Bytef*>(bytes.data() + pos));
      pos += used;
      const size_t made = sizeof buf - z.avail_out;
      if (out.size() + made > most) {
        inflateEnd(&z);
        fail("it decompresses to more than " + std::to_string(most) + " bytes", pos);
      }
      out.append(buf, made);
      if (rc == Z_STREAM_END) break;
      if (rc != Z_OK && rc != Z_BUF_ERROR) {
        const std::string why = z.msg ? z.msg : "corrupt data";
        inflateEnd(&z);
        fail(why, pos);
      }
      // No progress with all input given: the data ends inside the member.
      if (used == 0 && made == 0) {
        inflateEnd(&z);
        fail("the data ends inside a compressed member", pos);
      }
    }
    inflateEnd(&z);
  }
  if (bytes.empty()) fail("empty file", 0);
  return out;
}

}  // namespace catoptric::import
