// The typed reads of a parameter's value (Parameters' members): one reading of the stored types for every
// section that looks a parameter up.
#include <cmath>

#include "core/io/c3d_sections.h"
#include "core/io/text.h"

namespace keypose::c3d {

const Parameter* Parameters::find(const std::string& key) const {
  auto it = entries.find(key);
  return it == entries.end() ? nullptr : &it->second;
}

std::optional<double> Parameters::number(const std::string& key, std::size_t index) const {
  const Parameter* p = find(key);
  if (!p || index >= p->count) return std::nullopt;
  switch (p->type) {
    case 1:
      return dec.d[p->data + index];
    case 2:
      return dec.i16(p->data + 2 * index);
    case 4:
      return dec.f32(p->data + 4 * index);
    default:
      return std::nullopt;
  }
}

std::optional<std::uint16_t> Parameters::word(const std::string& key, std::size_t index) const {
  const Parameter* p = find(key);
  if (!p || index >= p->count) return std::nullopt;
  if (p->type == 2) return dec.u16(p->data + 2 * index);
  if (p->type == 1) return dec.d[p->data + index];
  if (p->type == 4) {
    const double v = dec.f32(p->data + 4 * index);
    if (!std::isfinite(v) || v < 0 || v > 65535) return std::nullopt;
    return static_cast<std::uint16_t>(std::lround(v));
  }
  return std::nullopt;
}

std::optional<std::vector<std::string>> Parameters::strings(const std::string& key) const {
  const Parameter* p = find(key);
  if (!p || p->type != -1) return std::nullopt;
  auto at = [&](std::size_t offset, std::size_t length) {
    return std::string(trim(std::string_view(reinterpret_cast<const char*>(dec.d + offset), length)));
  };
  std::vector<std::string> out;
  if (p->dims.empty()) {
    out.push_back(at(p->data, p->count));
    return out;
  }
  const std::size_t length = static_cast<std::size_t>(p->dims[0]);
  if (length == 0) return out;
  const std::size_t n = p->count / length;
  for (std::size_t i = 0; i < n; ++i) out.push_back(at(p->data + i * length, length));
  return out;
}

std::optional<std::string> Parameters::text(const std::string& key) const {
  auto s = strings(key);
  if (!s || s->empty()) return std::nullopt;
  return (*s)[0];
}

}  // namespace keypose::c3d
