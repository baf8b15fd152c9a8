// libFuzzer entry point for the TRC reader: any bytes give a Take or an Error, never a crash, hang or leak,
// and a Take keeps its shape invariants (no NaN, valid and labels matching the positions).
//   bash scripts/fuzz.sh   (builds it with the CMake preset fuzz into build/fuzz/, then runs it)
//   build/fuzz/fuzz_read_trc -max_total_time=60 corpus/ seeds/   (seeds: the conformance TRC files)
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/io/read_trc.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const keypose::ByteView bytes(data, size);
  (void)keypose::looks_like_trc(bytes);
  const keypose::Result<keypose::Take> r = keypose::read_trc(bytes);
  if (r.ok()) {
    const keypose::Take& t = r.value();
    if (t.positions.rows() != t.valid.rows() || t.positions.cols() != 3 * t.valid.cols() ||
        t.valid.cols() != static_cast<Eigen::Index>(t.labels.size()) || t.positions.rows() == 0 ||
        t.positions.array().isNaN().any() || !(t.fps > 0) || !std::isfinite(t.fps))
      __builtin_trap();
  } else if (r.error().message.rfind("TRC", 0) != 0) {
    __builtin_trap();
  }
  return 0;
}
