#include <algorithm>
#include <cstdlib>

#include "core/io/c3d_sections.h"
#include "core/io/text.h"

namespace keypose::c3d {

namespace {

// The section's block count (byte 3) is wrong in some files (Dance.c3d says 3 of 6): the section runs at
// least to the header's data start; the entry chain and its terminator decide where it really ends.
std::size_t section_end(ByteView bytes, const Header& header) {
  const std::size_t blocks = bytes.data[header.param_start + 2];
  std::size_t end = header.param_start + std::max<std::size_t>(blocks, 1) * kBlock;
  if (header.data_start > header.param_block)
    end = std::max(end, (static_cast<std::size_t>(header.data_start) - 1) * kBlock);
  return std::min(end, bytes.size);
}

}  // namespace

// Entries are chained by their "offset to next" word, which is also how a parameter missing its
// description-length byte (mocap36.c3d) is read correctly: the description is only looked for when the
// chain leaves room for it, and it is never needed.
Parameters read_parameters(ByteView bytes, const Header& header, std::vector<std::string>& warnings) {
  const Decoder& dec = header.dec;
  const std::size_t end = section_end(bytes, header);
  std::map<int, std::string> group_names;
  struct Pending {
    int group;
    std::string name;
    Parameter p;
  };
  std::vector<Pending> pending;
  std::size_t o = header.param_start + 4;
  for (int guard = 0; guard < 100000 && o + 2 <= end; ++guard) {
    const int name_length = static_cast<std::int8_t>(dec.d[o]);
    const int id = static_cast<std::int8_t>(dec.d[o + 1]);
    if (name_length == 0 || id == 0) break;                                 // end of section
    const std::size_t n = static_cast<std::size_t>(std::abs(name_length));  // negative = locked
    if (o + 2 + n + 2 > end) {
      warnings.push_back("C3D: parameter section ends inside an entry at byte " + std::to_string(o));
      break;
    }
    const std::string name =
        to_upper(trim(std::string_view(reinterpret_cast<const char*>(dec.d + o + 2), n)));
    const std::size_t offset_word = o + 2 + n;
    const int offset = dec.i16(offset_word);
    const std::size_t next = offset > 0 ? offset_word + static_cast<std::size_t>(offset) : 0;
    const std::size_t limit = (next > 0 && next <= end) ? next : end;
    if (id < 0) {
      group_names[-id] = name;
    } else {
      std::size_t p = offset_word + 2;
      bool ok = p + 2 <= limit;
      Parameter param;
      if (ok) {
        param.type = static_cast<std::int8_t>(dec.d[p]);
        const int ndims = dec.d[p + 1];
        p += 2;
        ok =
            p + ndims <= limit && (param.type == -1 || param.type == 1 || param.type == 2 || param.type == 4);
        if (ok) {
          param.count = 1;
          for (int k = 0; k < ndims; ++k) {
            param.dims.push_back(dec.d[p + k]);
            param.count *= dec.d[p + k];
          }
          p += ndims;
          param.data = p;
          ok = param.count * static_cast<std::size_t>(std::abs(param.type)) <= limit - p;
        }
      }
      if (ok) {
        pending.push_back({id, name, param});
      } else {
        warnings.push_back("C3D: parameter " + name + " (group " + std::to_string(id) +
                           ") is malformed and was ignored");
      }
    }
    if (next == 0 || next <= o || next > end) break;  // 0 marks the last entry
    o = next;
  }
  Parameters params{dec, {}};
  for (auto& e : pending) {
    auto g = group_names.find(e.group);
    const std::string group = g != group_names.end() ? g->second : "GROUP" + std::to_string(e.group);
    params.entries.emplace(group + ":" + e.name, std::move(e.p));
  }
  return params;
}

}  // namespace keypose::c3d
