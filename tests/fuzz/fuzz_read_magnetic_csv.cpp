// libFuzzer entry point for the magnetic-capture CSV reader: any bytes give a Take or an Error, never a
// crash, hang or leak, and a Take keeps its shape invariants (33 body markers, no NaN, a positive finite
// rate).
//   bash scripts/fuzz.sh   (builds it with the CMake preset fuzz into build/fuzz/, then runs it)
//   build/fuzz/fuzz_read_magnetic_csv -max_total_time=60 corpus/   (seed: written by write_magnetic_csv)
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/body/body_model.h"
#include "core/io/read_magnetic_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const keypose::ByteView bytes(data, size);
  (void)keypose::looks_like_magnetic_csv(bytes);
  const keypose::Result<keypose::Take> r = keypose::read_magnetic_csv(bytes);
  if (r.ok()) {
    const keypose::Take& t = r.value();
    if (t.positions.rows() != t.valid.rows() || t.positions.cols() != 3 * keypose::kBodyMarkerCount ||
        t.valid.cols() != keypose::kBodyMarkerCount || t.labels.size() != keypose::kBodyMarkerCount ||
        t.positions.rows() == 0 || !t.positions.allFinite() || !(t.fps > 0) || !std::isfinite(t.fps))
      __builtin_trap();
  } else if (r.error().message.rfind("magnetic CSV", 0) != 0) {
    __builtin_trap();
  }
  return 0;
}
