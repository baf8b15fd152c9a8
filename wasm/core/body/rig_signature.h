// The key a rig is remembered by: its marker or joint labels, whatever their order. The app keys the user's
// mapping fixes by it (web/src/io/mapping-store.js rigSignature, which this matches for ASCII labels), and
// `keypose index build --mapping FILE` applies a fix to the takes whose rig has the fix's signature.
#pragma once

#include <string>
#include <vector>

namespace keypose {

// "<#labels>-<8 hex digits>": FNV-1a (32 bit) over the code points of the labels sorted and joined by "\n".
std::string rig_signature(const std::vector<std::string>& labels);

}  // namespace keypose
