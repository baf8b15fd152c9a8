// The takes an `index build` run is given: folders (read recursively), manifests (read_manifest.h) and
// single motion files, as one list in path order.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/result.h"

namespace keypose::cli {

struct ArchiveInput {
  std::string path;  // what the file is opened as, and the archive's takes.path: INPUT/relative for a folder,
                     // the manifest's folder joined with its entry, a single file as given
  std::string key;   // the path relative to its input root (a folder's, the manifest's entry, a file's name):
                     // the shard's hash is taken of it, so shards agree wherever the archive is mounted
  std::optional<std::string> music;  // the manifest's music (resolved like path); else the audio beside it
  nlohmann::json metadata = nlohmann::json::object();
  // Found by a folder scan: a .json or .csv there whose content no reader recognises (a choreography file, a
  // table of intervals) is not a take and is passed over, where a file named explicitly would be an error.
  bool found_in_folder = false;
};

// In a folder, the motion files by extension (c3d, trc, bvh, amc, json, csv; any case), except the
// companions that are not takes: config.json (the music offset, music_offset_beside.h), *.truth.json
// (synth ground truth) and *.mapping.json. Files whose name starts with '.' and hidden folders are skipped.
// A file that is not a manifest (.csv, .jsonl, .ndjson) is a take. kIoError for an input that does not
// exist; a manifest's own errors (kMalformedFile, with its line). The same path given twice is listed once.
Result<std::vector<ArchiveInput>> list_archive_inputs(const std::vector<std::string>& inputs);

}  // namespace keypose::cli
