// FNV-1a, 64 bit: the archive index's stable hashes (a take's id and shard from its path, a file's content
// hash for resuming). Not cryptographic: it tells a changed file or another path apart, and is the same on
// every machine, so shards and runs agree.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace keypose::cli {

constexpr std::uint64_t kFnv1aOffset = 0xcbf29ce484222325ull;

// Continues `hash` over the bytes (start with kFnv1aOffset).
inline std::uint64_t fnv1a_64(std::string_view bytes, std::uint64_t hash = kFnv1aOffset) {
  for (unsigned char c : bytes) hash = (hash ^ c) * 0x100000001b3ull;
  return hash;
}

inline std::string hex64(std::uint64_t value) {
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(value));
  return out;
}

}  // namespace keypose::cli
