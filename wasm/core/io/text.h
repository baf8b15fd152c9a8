// Text helpers the readers share: trimming padding and changing case, so that every format compares names,
// units and keywords the same way. ASCII only (the formats' keywords are ASCII; other bytes are kept as they
// are).
#pragma once

#include <string>
#include <string_view>

namespace keypose {

// `s` without leading and trailing white space (space, \t, \r, \n, \v, \f) and NUL bytes (C3D pads its
// strings with either spaces or NULs). A view into `s`.
std::string_view trim(std::string_view s);

// `s` with A–Z turned to a–z (to_lower) or a–z to A–Z (to_upper).
std::string to_lower(std::string_view s);
std::string to_upper(std::string_view s);

// A number as people read it in a message: at most two decimals, no trailing zeros (25 → "25", 29.97 →
// "29.97").
std::string number_text(double v);

}  // namespace keypose
