#include "core/lowdim/compare_prototypes.h"

#include "core/lowdim/prepare_comparison.h"
#include "core/lowdim/rebuild_cycle.h"

namespace keypose {

Result<PrototypeComparison> compare_prototypes(const std::vector<LowDimTake>& takes,
                                               const LowDimOptions& options) {
  auto prepared = prepare_comparison(takes, options);
  if (!prepared) return prepared.error();
  PrototypeComparison out = std::move(prepared).value();
  out.keypose_total_mm.assign(out.max_dims, 0.0);
  out.uniform_total_mm.assign(out.max_dims, 0.0);
  std::vector<int> every_dims(out.max_dims);
  for (int d = 1; d <= out.max_dims; ++d) every_dims[d - 1] = d;
  for (size_t i = 0; i < out.takes.size(); ++i) {
    auto rebuilt = rebuild_cycle(out, static_cast<int>(i), every_dims, false);
    if (!rebuilt)
      return make_error(rebuilt.error().code, "take '" + takes[i].name + "': " + rebuilt.error().message);
    out.takes[i].by_dims = std::move(rebuilt->errors);
    for (int d = 1; d <= out.max_dims; ++d) {
      out.keypose_total_mm[d - 1] += out.takes[i].by_dims[d - 1].keypose.end_effector_accumulated_mm;
      out.uniform_total_mm[d - 1] += out.takes[i].by_dims[d - 1].uniform.end_effector_accumulated_mm;
    }
  }
  return out;
}

}  // namespace keypose
