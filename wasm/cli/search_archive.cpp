#include "cli/search_archive.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/archive_db.h"
#include "cli/cli_io.h"
#include "cli/options.h"
#include "cli/read_take_file.h"
#include "core/archive/descriptor_blob.h"
#include "core/archive/search_poses.h"
#include "core/body/prepare_body_motion.h"

namespace keypose::cli {

const char* const kIndexSearchUsage =
    "index search ARCHIVE.sqlite (--take PATH --time S | --pose FILE) [-k 10] [--mirror] [--exclude-take] "
    "[--body whole|upper|lower] [--descriptor positions|relational]";

namespace {

struct Query {
  PoseDescriptor descriptor{};
  nlohmann::json about;  // how the query was found, printed with the results
};

// The pose of a take file at time_s (the frame nearest it), as index_take describes a keypose.
Result<Query> pose_of_file(const std::string& path, double time_s) {
  auto take = read_take_file(path);
  if (!take) return take.error();
  auto motion = prepare_body_motion(std::move(*take));
  if (!motion) return make_error(motion.error().code, path + ": " + motion.error().message);
  const int frames = static_cast<int>(motion->positions.rows());
  if (frames == 0) return make_error(ErrorCode::kMalformedFile, path + ": the take has no frame");
  const int frame = std::clamp(static_cast<int>(std::lround(time_s * motion->fps)), 0, frames - 1);
  Query q;
  q.descriptor = pose_descriptor(*motion, frame, pose_descriptor_body_height(*motion));
  q.about = {{"file", path}, {"frame", frame}, {"time", motion->fps > 0 ? frame / motion->fps : 0}};
  return q;
}

PoseRegion region_of(const std::string& body) {
  return body == "upper"   ? PoseRegion::kUpperBody
         : body == "lower" ? PoseRegion::kLowerBody
                           : PoseRegion::kWholeBody;
}

}  // namespace

int run_index_search(const Args& given) {
  // -k is the usual name of the count of neighbours; the option parser knows --NAME only.
  Args args = given;
  for (std::string& a : args)
    if (a == "-k") a = "--k";
  std::optional<std::string> take_path, pose_file;
  double time_s = 0;
  PoseSearchOptions search;
  std::string body = "whole", descriptor = search_vector_kind_name(search.kind);
  bool exclude_take = false;
  std::vector<std::string> archive;
  Options parser("index search", kIndexSearchUsage);
  parser.text("--take", take_path, "the query's take: its keypose nearest --time, or its pose at --time")
      .number("--time", time_s, "seconds from the take's first frame", {0})
      .text("--pose", pose_file, "the query pose: a one-frame joint JSON or TRC, or a take's first frame")
      .integer("--k", search.k, "how many keyposes to print (also -k)", {1, 10000})
      .flag("--mirror", search.mirror, "also match the pose's mirror image (danced to the other side)")
      .flag("--exclude-take", exclude_take, "leave out the keyposes of the query's own take")
      .choice("--body", body, {"whole", "upper", "lower"}, "the part of the body compared")
      .choice("--descriptor", descriptor, {"positions", "relational"},
              "what is compared (docs/archive-schema.md)")
      .positionals(archive, 1, 1);
  if (auto exit = parser.parse(args)) return *exit;
  if (take_path.has_value() == pose_file.has_value())
    return parser.fail("give --take PATH --time S or --pose FILE");
  if (take_path && !parser.given("--time")) return parser.fail("--take needs --time S");
  if (pose_file && (parser.given("--time") || exclude_take))
    return parser.fail("--time and --exclude-take go with --take");
  search.region = region_of(body);
  search.kind = *parse_search_vector_kind(descriptor);

  auto db = ArchiveDb::open_to_read(archive[0]);
  if (!db) return print_error(db.error());
  auto stored = db->keyposes();
  if (!stored) return print_error(stored.error());

  // The query: the take's keypose nearest the time when the archive has the take, else the file's pose.
  Query query;
  const StoredKeypose* from_archive = nullptr;
  if (take_path)
    for (const StoredKeypose& k : *stored)
      if (k.take == *take_path &&
          (!from_archive || std::abs(k.time_s - time_s) < std::abs(from_archive->time_s - time_s)))
        from_archive = &k;
  if (from_archive) {
    auto d = decode_descriptor_blob(from_archive->descriptor);
    if (!d)
      return print_error(make_error(d.error().code, archive[0] + ": " + *take_path + " at " +
                                                        std::to_string(from_archive->time_s) +
                                                        " s: " + d.error().message));
    query.descriptor = *d;
    query.about = {{"take", *take_path},
                   {"time", from_archive->time_s},
                   {"bar", from_archive->bar},
                   {"count", from_archive->count},
                   {"in_archive", true}};
  } else {
    auto q = pose_of_file(take_path ? *take_path : *pose_file, take_path ? time_s : 0);
    if (!q) {
      Error e = q.error();
      if (take_path)
        e.message = *take_path + " is not in " + archive[0] + " and cannot be read as a take: " + e.message;
      return print_error(e);
    }
    query = std::move(*q);
    query.about["in_archive"] = false;
  }

  std::vector<const StoredKeypose*> candidates;
  std::vector<float> block;
  block.reserve(stored->size() * static_cast<std::size_t>(search_vector_size(search.kind)));
  for (const StoredKeypose& k : *stored) {
    if (exclude_take && take_path && k.take == *take_path) continue;
    auto d = decode_descriptor_blob(k.descriptor);
    if (!d)
      return print_error(make_error(d.error().code, archive[0] + ": the keypose of " + k.take + " at " +
                                                        std::to_string(k.time_s) +
                                                        " s: " + d.error().message));
    append_search_vector(search.kind, *d, block);
    candidates.push_back(&k);
  }
  const auto matches = search_poses(block.data(), candidates.size(), query.descriptor, search);
  nlohmann::json results = nlohmann::json::array();
  for (const PoseMatch& m : matches) {
    const StoredKeypose& k = *candidates[static_cast<std::size_t>(m.index)];
    results.push_back({{"take", k.take},
                       {"time", k.time_s},
                       {"bar", k.bar},
                       {"count", k.count},
                       {"distance", m.distance},
                       {"mirrored", m.mirrored}});
  }
  return print_json({{"results", results},
                     {"query", query.about},
                     {"keyposes", candidates.size()},
                     {"descriptor", descriptor},
                     {"body", body},
                     {"mirror", search.mirror}});
}

}  // namespace keypose::cli
