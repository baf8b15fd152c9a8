#include "cli/index_take_file.h"

#include <optional>

#include <nlohmann/json.hpp>

#include "cli/cli_io.h"
#include "cli/find_audio_beside.h"
#include "cli/fnv1a_hash.h"
#include "cli/music_offset_beside.h"
#include "cli/read_audio.h"
#include "cli/read_take_file.h"
#include "core/archive/descriptor_blob.h"
#include "core/body/prepare_body_motion.h"
#include "core/body/rig_signature.h"
#include "core/io/read_take.h"
#include "core/io/text.h"

namespace keypose::cli {
namespace {

bool is_json_or_csv(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const std::string ext = dot == std::string::npos ? "" : to_lower(path.substr(dot + 1));
  return ext == "json" || ext == "csv";
}

std::string view(const std::vector<std::uint8_t>& bytes) {
  return std::string(bytes.begin(), bytes.end());
}

nlohmann::json mapping_json(const BodyMapping& m) {
  nlohmann::json parts = nlohmann::json::object();
  for (std::size_t i = 0; i < m.parts.size() && i < m.sources.size(); ++i)
    if (!m.sources[i].empty()) parts[m.parts[i]] = m.sources[i];
  return {{"rig", m.rig},
          {"parts", parts},
          {"missing", m.missing},
          {"analyses_unavailable", m.analyses_unavailable},
          {"scale", m.scale},
          {"scale_basis", m.scale_basis},
          {"turned_upright", m.turned_upright}};
}

KeyposeRow keypose_row(const IndexedKeypose& k, int ordinal, KeyposeMethod method) {
  KeyposeRow row;
  row.ordinal = ordinal;
  row.time_s = k.keypose.time_s;
  row.frame = k.keypose.frame;
  row.beat = k.keypose.beat;
  row.bar = k.bar;
  row.count = k.count;
  row.method = keypose_method_name(method);
  row.source = keypose_source_name(k.keypose.source);
  row.confidence = k.confidence;
  row.descriptor = encode_descriptor_blob(k.descriptor);
  row.mirrored = encode_descriptor_blob(k.mirrored);
  return row;
}

}  // namespace

IndexOutcome index_take_file(const ArchiveInput& input, const IndexRunOptions& options,
                             const std::map<std::string, StoredState>& stored) {
  IndexOutcome out;
  out.error.path = input.path;
  out.error.options_hash = options.options_hash;
  auto fail = [&](const Error& e) {
    out.kind = IndexOutcome::Kind::kFailed;
    out.error.code = error_code_name(e.code);
    out.error.message = e.message;
    return out;
  };

  // Everything the rows depend on, hashed: the motion, an AMC's skeleton, the music and where it starts.
  auto bytes = read_file_bytes(input.path);
  if (!bytes) return fail(bytes.error());
  if (input.found_in_folder && is_json_or_csv(input.path) &&
      detect_motion_format(*bytes, "") == MotionFormat::kUnknown) {
    out.kind = IndexOutcome::Kind::kNotATake;  // by content; the name alone made it a candidate
    return out;
  }
  std::uint64_t hash = fnv1a_64(view(*bytes));
  std::vector<std::uint8_t> companion;
  if (detect_motion_format(*bytes, input.path) == MotionFormat::kAmc) {
    auto asf = read_file_bytes(asf_path_for_amc(input.path));
    if (!asf)
      return fail(make_error(ErrorCode::kIoError,
                             input.path + ": an AMC file needs its ASF skeleton; " + asf.error().message));
    companion = std::move(*asf);
    hash = fnv1a_64(view(companion), fnv1a_64("\x01asf", hash));
  }
  const std::optional<std::string> music_path = input.music ? input.music : find_audio_beside(input.path);
  std::vector<std::uint8_t> music_bytes;
  const double offset_s = music_path && !input.music ? music_offset_beside(input.path) : 0;
  if (music_path) {
    auto music = read_file_bytes(*music_path);
    if (!music) return fail(music.error());
    music_bytes = std::move(*music);
    hash = fnv1a_64(view(music_bytes), fnv1a_64("\x01music" + std::to_string(offset_s), hash));
  }
  hash = fnv1a_64(input.metadata.dump(), fnv1a_64("\x01metadata", hash));
  out.error.content_hash = hex64(hash);

  const auto known = stored.find(input.path);
  if (known != stored.end() && known->second.content_hash == out.error.content_hash &&
      known->second.options_hash == options.options_hash) {
    out.kind = IndexOutcome::Kind::kSkipped;
    return out;
  }

  auto take = read_take(*bytes, input.path, companion);
  if (!take) return fail(make_error(take.error().code, input.path + ": " + take.error().message));
  bytes->clear();
  bytes->shrink_to_fit();
  const std::string signature = rig_signature(take->labels);
  for (const RigMappingFix& m : options.mappings)
    if (m.signature.empty() || m.signature == signature) take->mapping_override = m.fix;
  const std::string format = take->format;
  const int marker_count = take->marker_count();
  auto motion = prepare_body_motion(std::move(*take));
  if (!motion) return fail(make_error(motion.error().code, input.path + ": " + motion.error().message));

  std::optional<AudioSignal> audio;
  if (music_path) {
    auto decoded = read_audio(*music_path);
    if (!decoded) return fail(decoded.error());
    audio = std::move(*decoded);
  }
  auto index = index_take(*motion, audio ? &*audio : nullptr, offset_s, options.core);
  if (!index) return fail(make_error(index.error().code, input.path + ": " + index.error().message));

  TakeRow& row = out.take;
  row.id = take_id_for_path(input.path);
  row.path = input.path;
  row.content_hash = out.error.content_hash;
  row.options_hash = options.options_hash;
  row.metadata = input.metadata.dump();
  row.music = music_path.value_or("");
  row.format = format;
  row.fps = motion->fps;
  row.frames = static_cast<int>(motion->positions.rows());
  row.duration_s = motion->fps > 0 ? row.frames / motion->fps : 0;
  row.markers_found = static_cast<int>(motion->found.cast<int>().sum());
  row.rig = motion->mapping.rig;
  nlohmann::json mapping = mapping_json(motion->mapping);
  mapping["signature"] = signature;
  mapping["file_markers"] = marker_count;
  row.mapping = mapping.dump();
  row.height_m = index->body_height_m;
  row.beats_source = index->no_beats.empty() ? beat_source_name(index->beats.source) : "none";
  row.beat_count = static_cast<int>(index->beats.times_s.size());
  row.tempo_bpm = index->beats.tempo_bpm;
  row.beats_per_bar = index->meter.beats_per_bar;
  row.meter_confidence = index->meter.confidence;
  std::vector<std::string> warnings = motion->warnings;
  if (!index->no_beats.empty()) warnings.push_back(index->no_beats);
  row.warnings = nlohmann::json(warnings).dump();
  for (std::size_t i = 0; i < index->keyposes.size(); ++i)
    row.keyposes.push_back(
        keypose_row(index->keyposes[i], static_cast<int>(i), options.core.keyposes.method));
  out.kind = IndexOutcome::Kind::kIndexed;
  return out;
}

}  // namespace keypose::cli
