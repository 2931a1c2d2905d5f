#include "cpf_mutator.hpp"

#include <algorithm>
#include <cstring>
#include <functional>
#include <limits>
#include <random>

#include "core/error.hpp"
#include "forest/file/forest_codec.hpp"

namespace catoptric::fuzz {

using forest::codec::crc_of;
using forest::codec::In;
using forest::codec::Out;

namespace {

constexpr char kMagic[8] = {'\x89', 'C', 'P', 'F', '\r', '\n', '\x1a', '\n'};
constexpr size_t kTableStart = 16, kEntryBytes = 24;
constexpr uint32_t kMaxSections = 64;  // beyond the reader's 16, so that limit stays fuzzed

// HEAD's fixed fields (docs/forest-format.md): u32 sizes, counts, grid bits, reserved; f64
// camera frame, half sizes, tolerances, background.
constexpr size_t kHeadU32[] = {116, 120, 140, 168, 172, 176, 180, 184, 188};
constexpr size_t kHeadF64[] = {4, 12, 20, 28, 36, 44, 52, 60, 68, 76, 84, 92, 100, 108, 124, 132, 144, 152, 160};

using Rng = std::minstd_rand;
using Edit = std::function<bool(std::string&)>;

size_t pick(Rng& rng, size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(rng); }

void put_u32(std::string& s, size_t at, uint32_t v) {
  for (int k = 0; k < 4; ++k) s[at + k] = char((v >> (8 * k)) & 255);
}
uint64_t get_le(const std::string& s, size_t at, int bytes) {
  uint64_t v = 0;
  for (int k = 0; k < bytes; ++k) v |= uint64_t(uint8_t(s[at + k])) << (8 * k);
  return v;
}

bool inflate(const std::string& wrapped, std::string& raw) {
  try {
    raw = forest::codec::inflate_payload(wrapped, 0, "fuzz");
    return true;
  } catch (const InputError&) {
    return false;
  }
}

// An integer near `v` or at an edge: what makes counts, references and steps go wrong.
uint64_t tweak(Rng& rng, uint64_t v) {
  switch (pick(rng, 10)) {
    case 0: return v + 1;
    case 1: return v - 1;
    case 2: return v + 1 + pick(rng, 16);
    case 3: return v - 1 - pick(rng, 16);
    case 4: return 0;
    case 5: return v * 2;
    case 6: return v ^ 1;  // a flag in the low bit: reversed, continues, a zigzag sign
    case 7: return v ^ 2;  // straight
    case 8: return uint64_t(1) << pick(rng, 64);
    default: return std::numeric_limits<uint64_t>::max() >> pick(rng, 64);
  }
}

// One mutation: picks a unit inside the file and edits it, re-encoding every layer above it.
class Mutation {
 public:
  Mutation(uint32_t seed, size_t max_size, ByteMutator mutate) : rng_(seed), max_(max_size), mutate_(mutate) {}

  bool section(CpfSection& s) {
    const std::string& t = s.tag;
    const Edit leaf = [this](std::string& b) { return this->leaf(b); };
    const Edit records = [this, leaf](std::string& b) { return this->records(b, leaf); };
    const auto wrapped = [this](Edit inner) { return [this, inner](std::string& b) { return this->wrapped(b, inner); }; };
    const size_t r = pick(10);
    if (t == "HEAD") return r < 5 ? head_field(s.stored) : bytes(s.stored);
    if (t == "STAT" || r == 0) return bytes(s.stored);  // raw, or a wrapper's own checks
    if (t == "SUBP") {
      if (r == 1) return blocks(s.stored, leaf);  // a block's stored (compressed) bytes
      if (r <= 3) return blocks(s.stored, wrapped(leaf));
      return blocks(s.stored, wrapped(records));
    }
    if (t == "ADDP" && r >= 3) return this->wrapped(s.stored, records);
    return this->wrapped(s.stored, leaf);
  }
  size_t pick(size_t n) { return fuzz::pick(rng_, n); }

 private:
  bool leaf(std::string& b) { return pick(3) == 0 ? varint(b) : bytes(b); }

  bool bytes(std::string& b) {
    const size_t n = b.size();
    b.resize(std::max(n, std::min(max_, 2 * n + 64)));
    b.resize(mutate_(reinterpret_cast<uint8_t*>(b.data()), n, b.size()));
    return true;
  }

  // Re-encodes one LEB128 varint (the bytes from a varint boundary to the next end byte) as
  // a value near it, so counts, chain references and deltas move without breaking framing.
  bool varint(std::string& b) {
    std::vector<size_t> starts;
    for (size_t k = 0; k < b.size(); ++k)
      if (k == 0 || uint8_t(b[k - 1]) < 0x80) starts.push_back(k);
    if (starts.empty()) return bytes(b);
    const size_t at = starts[pick(starts.size())];
    uint64_t v = 0;
    size_t end = at;
    for (int shift = 0; end < b.size() && shift < 64; shift += 7) {
      const uint8_t c = uint8_t(b[end++]);
      v |= uint64_t(c & 0x7f) << shift;
      if (c < 0x80) break;
    }
    Out o;
    o.var(tweak(rng_, v));
    b.replace(at, end - at, o.b);
    return true;
  }

  bool head_field(std::string& h) {
    if (h.size() < 192) return bytes(h);
    if (pick(4) == 0) {
      const size_t at = kHeadF64[pick(std::size(kHeadF64))];
      const double old = [&] { double d; const uint64_t u = get_le(h, at, 8); std::memcpy(&d, &u, 8); return d; }();
      const double values[] = {0, -0.0, -1, 1e-300, 4e-324, 1e300, old * 2, old / 2, -old,
                               std::nextafter(old, 0.0), std::numeric_limits<double>::infinity(),
                               std::numeric_limits<double>::quiet_NaN()};
      uint64_t u;
      std::memcpy(&u, &values[pick(std::size(values))], 8);
      for (int k = 0; k < 8; ++k) h[at + k] = char((u >> (8 * k)) & 255);
      return true;
    }
    const size_t at = kHeadU32[pick(std::size(kHeadU32))];
    put_u32(h, at, uint32_t(tweak(rng_, get_le(h, at, 4))));
    return true;
  }

  bool wrapped(std::string& stored, const Edit& inner) {
    std::string raw;
    if (!inflate(stored, raw) || !inner(raw)) return false;
    stored = forest::codec::deflate_payload(raw);
    return true;
  }

  // Edits one record, or duplicates, drops or swaps records.
  bool records(std::string& seq, const Edit& inner) {
    std::vector<std::string> r;
    if (!split_records(seq, r) || r.empty()) return leaf(seq);
    const size_t i = pick(r.size()), j = pick(r.size());
    switch (pick(10)) {
      case 0: r.insert(r.begin() + long(j), r[i]); break;
      case 1: r.erase(r.begin() + long(i)); break;
      case 2: std::swap(r[i], r[j]); break;
      default:
        if (!inner(r[i])) return false;
    }
    seq = join_records(r);
    return true;
  }

  // Edits one block, or duplicates or drops one.
  bool blocks(std::string& subp, const Edit& inner) {
    std::vector<std::string> b;
    if (!split_blocks(subp, b) || b.empty()) return bytes(subp);
    const size_t i = pick(b.size());
    switch (pick(12)) {
      case 0: b.insert(b.begin() + long(pick(b.size())), b[i]); break;
      case 1: b.erase(b.begin() + long(i)); break;
      default:
        if (!inner(b[i])) return false;
    }
    subp = join_blocks(b);
    return true;
  }

  Rng rng_;
  size_t max_;
  ByteMutator mutate_;
};

// Every record of a section (ADDP inflated, or every SUBP block's), for crossover donors.
std::vector<std::string> section_records(const CpfSection& s) {
  std::vector<std::string> out, blocks, r;
  std::string raw;
  if (s.tag == "ADDP") {
    if (inflate(s.stored, raw)) split_records(raw, out);
  } else if (s.tag == "SUBP" && split_blocks(s.stored, blocks)) {
    for (const std::string& b : blocks)
      if (inflate(b, raw) && split_records(raw, r)) out.insert(out.end(), r.begin(), r.end()), r.clear();
  }
  return out;
}

// Replaces one record of `s` with `donor`, re-encoding the layers above it.
bool replace_record(CpfSection& s, const std::string& donor, Rng& rng) {
  std::vector<std::string> blocks, r;
  auto in_payload = [&](std::string& wrapped) {
    std::string raw;
    if (!inflate(wrapped, raw) || !split_records(raw, r) || r.empty()) return false;
    r[pick(rng, r.size())] = donor;
    wrapped = forest::codec::deflate_payload(join_records(r));
    return true;
  };
  if (s.tag == "ADDP") return in_payload(s.stored);
  if (!split_blocks(s.stored, blocks) || blocks.empty() || !in_payload(blocks[pick(rng, blocks.size())]))
    return false;
  s.stored = join_blocks(blocks);
  return true;
}

CpfSection* find_section(CpfFile& f, const std::string& tag) {
  for (CpfSection& s : f.sections)
    if (s.tag == tag) return &s;
  return nullptr;
}

// After records were added or dropped, HEAD's count of them follows (NAME: sphere names,
// ADDP: additive patches), so the file is not refused at the count alone.
void recount(CpfFile& f, const CpfSection& changed) {
  CpfSection* head = find_section(f, "HEAD");
  std::string raw;
  std::vector<std::string> records;
  if (!head || head->stored.size() < 192 || !inflate(changed.stored, raw)) return;
  if (changed.tag == "ADDP" && split_records(raw, records)) put_u32(head->stored, 176, uint32_t(records.size()));
  if (changed.tag == "NAME" && split_records(raw, records)) put_u32(head->stored, 168, uint32_t(records.size()));
}

}  // namespace

bool parse_cpf(const std::string& bytes, CpfFile& out) {
  if (bytes.size() < kTableStart || std::memcmp(bytes.data(), kMagic, 8) != 0) return false;
  out.version = uint32_t(get_le(bytes, 8, 4));
  const uint64_t n = get_le(bytes, 12, 4);
  if (n == 0 || n > kMaxSections || bytes.size() < kTableStart + kEntryBytes * n + 4) return false;
  out.sections.clear();
  for (uint64_t k = 0; k < n; ++k) {
    const size_t e = kTableStart + kEntryBytes * k;
    const uint64_t offset = get_le(bytes, e + 8, 8), length = get_le(bytes, e + 16, 8);
    if (offset > bytes.size() || length > bytes.size() - offset) return false;
    out.sections.push_back({bytes.substr(e, 4), bytes.substr(offset, length)});
  }
  return true;
}

std::string write_cpf(const CpfFile& file) {
  Out o;
  o.b.append(kMagic, 8);
  o.u32(file.version);
  o.u32(uint32_t(file.sections.size()));
  uint64_t at = kTableStart + kEntryBytes * file.sections.size() + 4;
  for (const CpfSection& s : file.sections) {
    o.b += (s.tag + std::string(4, ' ')).substr(0, 4);
    o.u32(crc_of(s.stored.data(), s.stored.size()));
    o.u64(at);
    o.u64(s.stored.size());
    at += s.stored.size();
  }
  o.u32(crc_of(o.b.data(), o.b.size()));
  for (const CpfSection& s : file.sections) o.b += s.stored;
  return o.b;
}

bool split_records(const std::string& bytes, std::vector<std::string>& out) {
  In in(bytes, 0, "records");
  try {
    while (in.left() > 0) {
      const uint64_t n = in.var();
      if (n > in.left()) return false;
      out.push_back(in.bytes(size_t(n)));
    }
  } catch (const InputError&) {
    return false;
  }
  return true;
}

std::string join_records(const std::vector<std::string>& records) {
  Out o;
  for (const std::string& r : records) o.var(r.size()), o.b += r;
  return o.b;
}

bool split_blocks(const std::string& bytes, std::vector<std::string>& out) {
  for (size_t at = 0; at < bytes.size();) {
    if (bytes.size() - at < 8) return false;
    const uint64_t len = get_le(bytes, at, 4);
    if (len > bytes.size() - at - 8) return false;
    out.push_back(bytes.substr(at + 8, len));
    at += 8 + len;
  }
  return true;
}

std::string join_blocks(const std::vector<std::string>& blocks) {
  Out o;
  for (const std::string& b : blocks) o.u32(uint32_t(b.size())), o.u32(crc_of(b.data(), b.size())), o.b += b;
  return o.b;
}

std::string mutate_cpf(const std::string& bytes, size_t max_size, uint32_t seed, ByteMutator mutate) {
  CpfFile f;
  if (!parse_cpf(bytes, f)) return {};
  Mutation m(seed, max_size, mutate);
  CpfSection& s = f.sections[m.pick(f.sections.size())];
  if (!m.section(s)) return {};
  if (m.pick(2) == 0) recount(f, s);
  std::string out = write_cpf(f);
  return out.size() <= max_size ? out : std::string();
}

std::string cross_cpf(const std::string& a, const std::string& b, size_t max_size, uint32_t seed) {
  CpfFile fa, fb;
  if (!parse_cpf(a, fa) || !parse_cpf(b, fb)) return {};
  Rng rng(seed);
  CpfSection& donor = fb.sections[pick(rng, fb.sections.size())];
  CpfSection* target = find_section(fa, donor.tag);
  if (!target) return {};
  const std::vector<std::string> records = section_records(donor);
  if (records.empty() || pick(rng, 3) == 0) {
    target->stored = donor.stored;
  } else if (!replace_record(*target, records[pick(rng, records.size())], rng)) {
    return {};
  }
  std::string out = write_cpf(fa);
  return out.size() <= max_size ? out : std::string();
}

}  // namespace catoptric::fuzz
