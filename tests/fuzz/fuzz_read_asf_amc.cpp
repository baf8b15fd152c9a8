// libFuzzer entry point for read_asf_amc: the input is split at the first "\n%%\n" into ASF and AMC text (or
// in half when there is none). Any bytes must give a Take or an Error, never a crash or a hang.
//   bash scripts/fuzz.sh   (builds it with the CMake preset fuzz into build/fuzz/, then runs it)
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/io/read_asf_amc.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::size_t split = text.find("\n%%\n");
  std::size_t amc_start = split == std::string_view::npos ? size / 2 : split + 4;
  if (split == std::string_view::npos) split = size / 2;
  auto result = keypose::read_asf_amc(keypose::ByteView(data, split),
                                      keypose::ByteView(data + amc_start, size - amc_start));
  if (result.ok()) {
    const keypose::Take& take = *result;
    if (take.positions.cols() != 3 * take.marker_count() || take.valid.rows() != take.frame_count())
      __builtin_trap();
  }
  return 0;
}
