// libFuzzer entry point for read_skeleton_json: any bytes must give a Take or an Error, never a crash.
//   clang++-14 -std=c++17 -g -O1 -fsanitize=fuzzer,address -I wasm -I /usr/include/eigen3 \
//     tests/fuzz/fuzz_read_skeleton_json.cpp wasm/core/io/read_skeleton_json.cpp wasm/core/result.cpp \
//     -o fuzz_read_skeleton_json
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
