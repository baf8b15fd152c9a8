// libFuzzer entry point for read_skeleton_json: any bytes must give a Take or an Error, never a crash.
//   bash scripts/fuzz.sh   (builds it with the CMake preset fuzz into build/fuzz/, then runs it)
#include <cstddef>
#include <cstdint>

#include "core/io/read_skeleton_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto result = keypose::read_skeleton_json(keypose::ByteView(data, size));
  if (result.ok()) {
    const keypose::Take& take = *result;
    if (take.positions.cols() != 3 * take.marker_count() || take.valid.rows() != take.frame_count())
      __builtin_trap();
    if (!take.positions.allFinite()) __builtin_trap();
  }
  return 0;
}
