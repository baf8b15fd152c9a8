#include "core/body/rig_signature.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>

namespace keypose {
namespace {

// The next code point of UTF-8 text at i (advancing i); a malformed byte stands for itself.
std::uint32_t next_code_point(const std::string& s, std::size_t& i) {
  const auto b = static_cast<unsigned char>(s[i++]);
  const int extra = b >= 0xF0 ? 3 : b >= 0xE0 ? 2 : b >= 0xC0 ? 1 : 0;
  std::uint32_t cp = extra == 3 ? b & 0x07 : extra == 2 ? b & 0x0F : extra == 1 ? b & 0x1F : b;
  for (int k = 0; k < extra && i < s.size(); ++k)
    cp = (cp << 6) | (static_cast<unsigned char>(s[i++]) & 0x3F);
  return cp;
}

}  // namespace

std::string rig_signature(const std::vector<std::string>& labels) {
  std::vector<std::string> sorted = labels;
  std::sort(sorted.begin(), sorted.end());
  std::string joined;
  for (std::size_t i = 0; i < sorted.size(); ++i) joined += (i ? "\n" : "") + sorted[i];
  std::uint32_t hash = 0x811c9dc5u;
  for (std::size_t i = 0; i < joined.size();) hash = (hash ^ next_code_point(joined, i)) * 0x01000193u;
  char hex[9];
  std::snprintf(hex, sizeof hex, "%08x", static_cast<unsigned>(hash));
  return std::to_string(labels.size()) + "-" + hex;
}

}  // namespace keypose
