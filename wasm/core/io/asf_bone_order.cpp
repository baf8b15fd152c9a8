// The order the bones are posed in: parents before children, every bone hanging from the root.
#include <algorithm>

#include "core/io/asf_amc_sections.h"

namespace keypose::asf_amc {

Result<std::vector<int>> bone_order(const Skeleton& asf) {
  std::vector<int> order;
  std::vector<int> stack(asf.root_children.rbegin(), asf.root_children.rend());
  while (!stack.empty()) {
    const int b = stack.back();
    stack.pop_back();
    order.push_back(b);
    for (auto it = asf.bones[b].children.rbegin(); it != asf.bones[b].children.rend(); ++it)
      stack.push_back(*it);
  }
  if (order.size() != asf.bones.size()) {
    for (const Bone& b : asf.bones)
      if (b.parent == -1 && std::find(asf.root_children.begin(), asf.root_children.end(),
                                      &b - asf.bones.data()) == asf.root_children.end())
        return asf_error(b.line, "bone '" + b.name + "' is not connected to the root in :hierarchy");
    return make_error(ErrorCode::kMalformedFile, "ASF: :hierarchy has a cycle");
  }
  return order;
}

}  // namespace keypose::asf_amc
