// A manifest of an archive: which takes to index, with their music and what is known about them.
//   CSV (a header line, RFC 4180 quoting):  path,music,title,performer,dance,place,year,licence,...
//   JSON Lines (.jsonl, .ndjson):           {"path": "...", "music": "...", "title": "...", ...}
// path is required; music optional (else the audio beside the take); every other column or key, named or not
// (title, performer, dance, place, year, licence or rights, anything else), is kept as the take's metadata.
// Relative paths are relative to the manifest's folder.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/result.h"

namespace keypose::cli {

struct ManifestEntry {
  std::string path;                  // as written in the manifest
  std::optional<std::string> music;  // as written
  nlohmann::json metadata = nlohmann::json::object();
  int line = 0;  // 1-based line in the manifest, for messages
};

// text: the manifest's contents; name: its file name (the extension picks CSV or JSON Lines; messages name
// it). kMalformedFile naming the line: a CSV without a path column, an unclosed quote, a JSON line that is
// not an object or has no string "path"; empty lines are skipped.
Result<std::vector<ManifestEntry>> read_manifest(const std::string& text, const std::string& name);

// True for the names read_manifest reads: .csv, .jsonl, .ndjson.
bool is_manifest_name(const std::string& name);

}  // namespace keypose::cli
