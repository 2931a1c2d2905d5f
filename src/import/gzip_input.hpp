// Gzip-compressed structure files (the form the Protein Data Bank distributes them in:
// 1abc.cif.gz, pdb1abc.ent.gz), decompressed in memory with zlib before they are parsed.
#pragma once

#include <cstddef>
#include <string>

namespace catoptric::import {

// The most bytes a compressed structure file may decompress to: twenty times the largest
// mmCIF entry of the PDB (about 50 MB uncompressed), and a bound on what a hostile file
// (a "zip bomb") can make the reader allocate.
inline constexpr size_t kMostGunzippedBytes = size_t(1) << 30;

// True when `bytes` begin with the gzip magic (1f 8b): such input is decompressed whatever its
// name says.
bool is_gzip(const std::string& bytes);

// The decompressed contents of every gzip member in `bytes`, in order (gzip files may be
// concatenations of members). Throws InputError "source: reason" for data that is not gzip,
// ends inside a member, fails its checksum, has bytes after the last member that are not a
// member, or would decompress to more than `most` bytes.
std::string gunzip(const std::string& bytes, const std::string& source,
                   size_t most = kMostGunzippedBytes);

}  // namespace catoptric::import
