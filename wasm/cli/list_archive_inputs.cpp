#include "cli/list_archive_inputs.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "cli/cli_io.h"
#include "cli/read_manifest.h"
#include "core/io/bytes.h"
#include "core/io/text.h"

namespace keypose::cli {
namespace {

namespace fs = std::filesystem;

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

bool is_take_file(const fs::path& p) {
  const std::string name = to_lower(p.filename().string());
  if (name.empty() || name[0] == '.') return false;
  if (name == "config.json" || ends_with(name, ".truth.json") || ends_with(name, ".mapping.json"))
    return false;
  const std::string ext = to_lower(p.extension().string());
  for (const char* e : {".c3d", ".trc", ".bvh", ".amc", ".json", ".csv"})
    if (ext == e) return true;
  return false;
}

Result<bool> add_folder(const fs::path& root, std::vector<ArchiveInput>& out) {
  std::error_code ec;
  fs::recursive_directory_iterator it(root, fs::directory_options::skip_permission_denied, ec), end;
  if (ec)
    return make_error(ErrorCode::kIoError, root.string() + ": cannot read the folder (" + ec.message() + ")");
  for (; it != end; it.increment(ec)) {
    if (ec) return make_error(ErrorCode::kIoError, root.string() + ": " + ec.message());
    const std::string name = it->path().filename().string();
    if (it->is_directory(ec)) {
      if (!name.empty() && name[0] == '.') it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file(ec) || !is_take_file(it->path())) continue;
    ArchiveInput input;
    input.path = it->path().generic_string();
    input.key = it->path().lexically_relative(root).generic_string();
    input.found_in_folder = true;
    out.push_back(std::move(input));
  }
  return true;
}

Result<bool> add_manifest(const fs::path& manifest, std::vector<ArchiveInput>& out) {
  auto bytes = read_file_bytes(manifest.string());
  if (!bytes) return bytes.error();
  auto entries = read_manifest(std::string(ByteView(*bytes).text()), manifest.string());
  if (!entries) return entries.error();
  const fs::path folder = manifest.parent_path();
  auto resolve = [&](const std::string& p) {
    const fs::path path(p);
    return (path.is_absolute() ? path : folder / path).lexically_normal().generic_string();
  };
  for (auto& entry : *entries) {
    ArchiveInput input;
    input.path = resolve(entry.path);
    input.key = fs::path(entry.path).lexically_normal().generic_string();
    if (entry.music) input.music = resolve(*entry.music);
    input.metadata = std::move(entry.metadata);
    out.push_back(std::move(input));
  }
  return true;
}

}  // namespace

Result<std::vector<ArchiveInput>> list_archive_inputs(const std::vector<std::string>& inputs) {
  std::vector<ArchiveInput> out;
  for (const std::string& input : inputs) {
    std::error_code ec;
    const fs::path path(input);
    Result<bool> added = true;
    if (fs::is_directory(path, ec)) {
      added = add_folder(path, out);
    } else if (fs::is_regular_file(path, ec)) {
      if (is_manifest_name(input)) {
        added = add_manifest(path, out);
      } else {
        ArchiveInput single;
        single.path = path.generic_string();
        single.key = path.filename().generic_string();
        out.push_back(std::move(single));
      }
    } else {
      return make_error(ErrorCode::kIoError, input + ": no such file or folder");
    }
    if (!added) return added.error();
  }
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.path < b.path; });
  out.erase(
      std::unique(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.path == b.path; }),
      out.end());
  return out;
}

}  // namespace keypose::cli
