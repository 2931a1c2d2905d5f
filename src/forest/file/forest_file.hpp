// The .cpf forest file: the CTM's result on disk, read back by drivers. Byte-level spec:
// docs/forest-format.md. Little-endian, sections with CRC32s, each patch a self-checking record,
// and a y-index of the subdivision patches so a scanline driver can read one band at a time.
//
// The reader treats every file as hostile: counts are checked against the bytes that hold them
// before anything is allocated, offsets against the file size, floats for finiteness, parents
// for order (a parent precedes its child, so there are no cycles). Every failure is an
// InputError "FILE: section TAG at byte N: reason".
//
// Files: forest_writer.cpp (encode_forest), forest_reader.cpp (the header, section table and
// small sections), forest_patch_reader.cpp (patch records and SUBP blocks), byte_sources.cpp,
// and file_layout.hpp (constants and encodings writer and reader share).
#pragma once

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "forest/forest.hpp"

namespace catoptric::forest::codec {
class In;
}

namespace catoptric::forest {

// Version 4 adds the optional section SHAD (the shading model of phong forests); version 3
// files are read as before.
inline constexpr uint32_t kForestFileVersion = 4;
inline constexpr uint32_t kOldestForestFileVersion = 3;

// The whole file in memory. Coordinates are stored on a grid of q = 2h / 2^k (h: the image
// plane's half height, k chosen so q <= tolerance / 4, docs/forest-format.md), so a forest
// read back differs from the one written by at most q / 2 per coordinate.
// `threads` encode the records and deflate the sections (0: all cores); the bytes do not
// depend on it.
std::string encode_forest(const Forest& forest, int threads = 0);
// Writes encode_forest(forest) to `path` through OutputFile (no partial file on error).
void write_forest_file(const Forest& forest, const std::string& path, int threads = 0);

// Where the reader's bytes come from.
class ByteSource {
 public:
  virtual ~ByteSource() = default;
  virtual uint64_t size() const = 0;
  // Reads exactly `n` bytes at `offset` (the caller has checked the range).
  virtual void read(uint64_t offset, size_t n, uint8_t* out) = 0;
};
std::unique_ptr<ByteSource> memory_bytes(std::string data);
std::unique_ptr<ByteSource> file_bytes(const std::string& path);  // InputError if unreadable

struct SectionInfo {
  char tag[5] = {0};
  uint32_t crc = 0;
  uint64_t offset = 0, length = 0;
};

struct YIndexEntry {
  double y_min = 0, y_max = 0;  // the patch's box rounded outwards to the grid
  uint64_t offset = 0;          // absolute offset of the compressed SUBP block holding the patch
  uint32_t slot = 0;            // the patch's place in that block
  uint32_t index = 0;           // the patch's number: its position in Forest::subdivision
};

class ForestFileReader {
 public:
  // Reads and checks the header, the section table and the small sections (HEAD, NAME, NODE,
  // YIDX). `name` is used in messages.
  ForestFileReader(std::unique_ptr<ByteSource> bytes, std::string name);
  // Everything but the patches (header fields, names, nodes).
  const Forest& header() const { return header_; }
  const std::vector<SectionInfo>& sections() const { return sections_; }
  // Subdivision index, sorted by y_max descending (top of the picture first).
  const std::vector<YIndexEntry>& y_index() const { return y_index_; }
  // Loads and checks both patch sections (section CRCs too). The records are decoded on up to
  // `threads` threads (0: all cores); the forest, and the error a bad file gets, do not depend
  // on it (a file that fails is read again on one thread, so the first bad record is named).
  // `meshes`: phong colour meshes expanded (else checked and left compact, ColourField::compact).
  Forest read_all(int threads = 0, bool meshes = true);
  // The same reading and checks, the same error for a bad file, without keeping the patches:
  // the memory of a batch of records, not of the forest.
  void verify_all(int threads = 0);
  static constexpr size_t kVerifyBatch = 4096;  // additive records verify_all decodes at a time
  // Reads one subdivision patch record through the index (its record CRC is checked).
  Patch read_subdivision_patch(const YIndexEntry& entry);
  uint64_t file_size() const { return bytes_->size(); }
  uint32_t version() const { return version_; }
  uint32_t additive_count() const { return additive_count_; }
  uint32_t subdivision_count() const { return subdivision_count_; }
  // The coordinate grid step q and the shared chains (loaded with the header).
  double quantum() const { return quantum_; }
  const std::vector<std::vector<Bezier>>& chains() const { return chains_; }

 private:
  // The constructor's steps, one per part of the file, in file order (docs/forest-format.md).
  struct HeadCounts {
    uint32_t spheres = 0, nodes = 0;
  };
  void read_section_table();
  HeadCounts read_head();
  void read_names(uint32_t spheres);
  void read_nodes(uint32_t nodes, uint32_t spheres);
  void read_chains();
  void read_stats();        // optional section STAT
  void read_shading();  // optional section SHAD (version 4)
  void read_block_table();  // SUBP's block headers
  void read_y_index();
  // Section access: the table entry, the payload with its CRC checked, a wrapped one inflated.
  const SectionInfo& section(const char* tag) const;
  std::string section_bytes(const SectionInfo& s);
  std::string inflated_section(const char* tag);
  // The records of the SUBP block at `offset` (the last block is cached); `next` gets the
  // offset of the block after it.
  const std::vector<std::string>& subdivision_block(uint64_t offset, uint64_t* next);
  // read_all's records decoded into `keep`, or checked and dropped where it is null; with
  // `compact`, phong meshes left compact as each record is decoded (read_all's `meshes`).
  void read_patches(int threads, Forest* keep, bool compact = false);
  void read_patches_on(int threads, Forest* keep, bool compact);
  // Patch records (forest_patch_reader.cpp): the whole record, and its parts.
  Patch decode_patch(const std::string& payload, uint64_t at, const std::string& where,
                     bool subdivision, bool compact = false);
  uint64_t decode_loops(codec::In& in, Patch& p);
  void decode_colour(codec::In& in, Patch& p, bool subdivision, uint64_t& segments);
  // Per node, the flat contribution that derived subdivision colours sum (forest.hpp): from
  // the ADDP records, scanned once on first use (only up to each record's colour).
  const std::vector<std::optional<Colour>>& contributions();
  // The index entry's rows are the patch's box rounded outwards to the grid.
  bool matches_index(const Patch& p, const YIndexEntry& e) const;
  std::unique_ptr<ByteSource> bytes_;
  std::string name_;
  std::vector<SectionInfo> sections_;
  Forest header_;
  std::vector<YIndexEntry> y_index_;
  uint32_t additive_count_ = 0, subdivision_count_ = 0;
  uint32_t version_ = 0;
  double quantum_ = 1;
  std::vector<std::vector<Bezier>> chains_;
  std::atomic<uint64_t> segments_built_{0};  // segments assembled so far (bounded: see the .cpp)
  uint64_t block_offset_ = 0;     // the cached SUBP block (0: none)
  std::vector<uint64_t> blocks_;  // absolute offsets of the SUBP blocks, in order
  std::optional<std::vector<std::optional<Colour>>> contributions_;
  std::vector<std::string> block_;
};

// Convenience: the whole forest from a file or from bytes in memory (fuzzing, tests).
Forest read_forest_file(const std::string& path);
Forest decode_forest(const std::string& data, const std::string& name);

}  // namespace catoptric::forest
