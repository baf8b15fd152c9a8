// Length units as files write them → metres: the one table every reader and writer converts with.
#pragma once

#include <optional>
#include <string_view>

namespace keypose {

struct LengthUnit {
  std::string_view name;  // the canonical short name: "mm", "cm", "dm", "m", "in" (or the spelling of in/K)
  double metres = 0;      // metres per unit
};

// The unit a file or an option names, case-insensitive and trimmed: mm, cm, dm, m and in, their spelled-out
// forms (millimetre(s), millimeter(s), ..., inch, inches), and "in/K" for 1/K inch (K > 0, the Acclaim ASF
// `:units length K`; CMU files use in/0.45). nullopt for anything else.
// For "in/K" the name is the (trimmed) spelling given: it views `spelling`, so keep that alive.
std::optional<LengthUnit> find_length_unit(std::string_view spelling);

}  // namespace keypose
