// Structure-aware mutation of .cpf forest files (docs/forest-format.md) for forest_fuzz.
//
// A byte mutation of a whole file almost always breaks a CRC, so the reader stops at the
// checksum and the decoders behind it are never reached. These mutations open the container,
// edit the bytes of one section where its decoder reads them (inflated for wrapped payloads,
// one record of ADDP or of a SUBP block, one block's stored bytes, HEAD's fields), then wrap
// them again and write fresh lengths, offsets and CRCs (section table, sections, SUBP blocks).
// The reader's CRC path itself stays fuzzed by the plain byte mutations the target mixes in.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace catoptric::fuzz {

// The byte-level mutation applied inside the unit chosen (LLVMFuzzerMutate in the fuzzer):
// mutates data[0, size) in place, may grow it up to max_size, returns the new size.
using ByteMutator = size_t (*)(uint8_t* data, size_t size, size_t max_size);

struct CpfSection {
  std::string tag;     // 4 bytes
  std::string stored;  // the payload as stored in the file
};
struct CpfFile {
  uint32_t version = 0;
  std::vector<CpfSection> sections;  // in table order
};

// Reads the container: magic, version, the section table and the bytes each entry points at.
// False if the bytes are no container (too short, bad magic, a count or range the file cannot
// hold). CRCs are not checked: a file the fuzzer holds may carry stale ones.
bool parse_cpf(const std::string& bytes, CpfFile& out);
// The container written back: sections back to back in table order after the table, with
// their lengths, offsets and CRCs, and the table's CRC.
std::string write_cpf(const CpfFile& file);

// Records as ADDP and a SUBP block hold them inflated: `var length`, payload, back to back.
bool split_records(const std::string& bytes, std::vector<std::string>& out);
std::string join_records(const std::vector<std::string>& records);
// SUBP's blocks: `u32 L`, `u32 CRC32`, L bytes (a wrapped payload). join_blocks writes the
// lengths and CRCs afresh.
bool split_blocks(const std::string& bytes, std::vector<std::string>& out);
std::string join_blocks(const std::vector<std::string>& blocks);

// One structure-aware mutation of `bytes`. Empty when `bytes` is no container, when the unit
// chosen cannot be opened (a payload that does not inflate, records that do not split) or when
// the result would be longer than max_size: the caller falls back to a plain byte mutation.
std::string mutate_cpf(const std::string& bytes, size_t max_size, uint32_t seed, ByteMutator mutate);
// Crossover: one section of `a` replaced by the same section of `b`, or one record of an ADDP
// or SUBP of `a` by one of `b`'s (so chains, nodes and patches of two forests meet). Empty
// when either is no container or the result would be longer than max_size.
std::string cross_cpf(const std::string& a, const std::string& b, size_t max_size, uint32_t seed);

}  // namespace catoptric::fuzz
