// searchPoses(descriptors, count, query, {k, mirror, body, descriptor}) → {ok, results: [{index, distance,
// mirrored}]}: the k poses of an archive nearest to a query pose (core/archive/search_poses.h, the same
// search as `keypose index search`). descriptors: count pose descriptors of 96 values each, row after row, as
// a Float32Array (body heights) or the archive's blob values as an Int16Array (value × 8192); query: one
// descriptor in the same type. The core keeps its copy of the last descriptors array it was given (and its
// relational vectors): the same array object again is searched without copying 1,000,000 × 96 values, so the
// page hands over a new array when the archive changes, never an array changed in place.
#include <cstdint>
#include <string>
#include <vector>

#include <emscripten/bind.h>

#include "bindings/js_convert.h"
#include "core/archive/descriptor_blob.h"
#include "core/archive/search_poses.h"

namespace keypose::bindings {
namespace {

constexpr double kMaxCount = 5e7;  // 5 × 10^7 descriptors: 9.6 GB of floats, beyond any wasm memory

// The last descriptors array copied into the core, and the search vectors made from it.
struct DescriptorStore {
  val array = val::undefined();
  std::size_t count = 0;
  bool int16 = false;
  std::vector<std::int16_t> blobs;  // Int16Array input
  std::vector<float> positions;     // Float32Array input
  std::vector<float> relational;    // made on the first relational search
};

DescriptorStore& store() {
  static DescriptorStore s;
  return s;
}

template <typename T>
void copy_from_js(const val& array, std::vector<T>& out, std::size_t n) {
  out.resize(n);
  val(emscripten::typed_memory_view(n, out.data())).call<void>("set", array.call<val>("subarray", 0, n));
}

PoseDescriptor descriptor_at(const DescriptorStore& s, std::size_t i) {
  PoseDescriptor d{};
  for (int v = 0; v < kPoseDescriptorSize; ++v)
    d[v] = s.int16 ? static_cast<float>(s.blobs[i * kPoseDescriptorSize + v] / kDescriptorBlobScale)
                   : s.positions[i * kPoseDescriptorSize + v];
  return d;
}

val search_poses_js(const val& descriptors, const val& count_value, const val& query_value,
                    const val& options) {
  const char* const usage = "searchPoses(descriptors, count, query, options)";
  const bool int16 = is_typed_array(descriptors, "Int16Array");
  if (!int16 && !is_typed_array(descriptors, "Float32Array"))
    return invalid_argument(std::string(usage) + ": descriptors must be a Float32Array or an Int16Array");
  if (!count_value.isNumber() || !(count_value.as<double>() >= 0) || count_value.as<double>() > kMaxCount ||
      count_value.as<double>() != static_cast<double>(static_cast<long long>(count_value.as<double>())))
    return invalid_argument(std::string(usage) + ": count must be a whole number from 0 to 5e7");
  const auto count = static_cast<std::size_t>(count_value.as<double>());
  const double length = descriptors["length"].as<double>();
  if (length < static_cast<double>(count) * kPoseDescriptorSize)
    return invalid_argument(
        std::string(usage) + ": descriptors hold " + std::to_string(static_cast<long long>(length)) +
        " values, fewer than count × 96 = " + std::to_string(count * kPoseDescriptorSize));
  if (!is_typed_array(query_value, int16 ? "Int16Array" : "Float32Array") ||
      query_value["length"].as<int>() != kPoseDescriptorSize)
    return invalid_argument(std::string(usage) +
                            ": query must be one descriptor, 96 values of the descriptors' type (" +
                            (int16 ? "Int16Array" : "Float32Array") + ")");
  PoseSearchOptions search;
  std::string body = "whole", kind = search_vector_kind_name(search.kind);
  OptionReader read(options, "searchPoses");
  read.integer("k", search.k, Range::between(1, 10000))
      .boolean("mirror", search.mirror)
      .text("body", body)
      .text("descriptor", kind);
  if (!read.ok()) return error_object(read.error());
  if (body != "whole" && body != "upper" && body != "lower")
    return invalid_argument("searchPoses: option body must be whole, upper or lower, got \"" + body + "\"");
  search.region = body == "upper"   ? PoseRegion::kUpperBody
                  : body == "lower" ? PoseRegion::kLowerBody
                                    : PoseRegion::kWholeBody;
  auto parsed_kind = parse_search_vector_kind(kind);
  if (!parsed_kind) return invalid_argument("searchPoses: option descriptor: " + parsed_kind.error().message);
  search.kind = *parsed_kind;

  DescriptorStore& s = store();
  if (!(descriptors.strictlyEquals(s.array) && s.count == count && s.int16 == int16)) {
    s = DescriptorStore{};
    if (int16)
      copy_from_js(descriptors, s.blobs, count * kPoseDescriptorSize);
    else
      copy_from_js(descriptors, s.positions, count * kPoseDescriptorSize);
    s.array = descriptors;
    s.count = count;
    s.int16 = int16;
  }
  PoseDescriptor query{};
  if (int16) {
    std::vector<std::int16_t> q;
    copy_from_js(query_value, q, kPoseDescriptorSize);
    for (int v = 0; v < kPoseDescriptorSize; ++v) query[v] = static_cast<float>(q[v] / kDescriptorBlobScale);
  } else {
    std::vector<float> q;
    copy_from_js(query_value, q, kPoseDescriptorSize);
    std::copy(q.begin(), q.end(), query.begin());
  }

  std::vector<PoseMatch> matches;
  if (search.kind == SearchVectorKind::kRelational) {
    if (s.relational.empty() && count > 0) {
      s.relational.reserve(count * static_cast<std::size_t>(search_vector_size(search.kind)));
      for (std::size_t i = 0; i < count; ++i)
        append_search_vector(search.kind, descriptor_at(s, i), s.relational);
    }
    matches = search_poses(s.relational.data(), count, query, search);
  } else if (int16) {
    auto found = search_pose_blobs(s.blobs.data(), count, query, search);
    if (!found) return error_object(found.error());
    matches = std::move(*found);
  } else {
    matches = search_poses(s.positions.data(), count, query, search);
  }
  val results = val::array();
  for (const PoseMatch& m : matches) {
    val r = val::object();
    r.set("index", m.index);
    r.set("distance", m.distance);
    r.set("mirrored", m.mirrored);
    results.call<void>("push", r);
  }
  val out = ok_object();
  out.set("results", results);
  return out;
}

}  // namespace
}  // namespace keypose::bindings

EMSCRIPTEN_BINDINGS(keypose_search_poses) {
  emscripten::function("searchPoses", &keypose::bindings::search_poses_js);
}
