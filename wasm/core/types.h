// The data that flows between the stages of the pipeline (see docs/architecture.md).
// Units travel with the data: seconds as double, a rate with its samples or frames, positions in metres.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace keypose {

// Frame-major storage so that one frame is contiguous (and copies straight into a JS Float32Array).
using MatrixRX = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
// The same in float, for takes as read and body motions: half the memory, and float resolves 0.1 µm at a
// metre, far below any capture's noise (the analysis itself runs in double: stages cast a frame or a block at
// a time, never the whole take).
using MatrixRXf = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using ValidityRX = Eigen::Array<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Decoded mono audio.
struct AudioSignal {
  std::vector<float> samples;  // #samples, nominally in [-1, 1]
  double sample_rate = 0;      // Hz
  double duration_s() const { return sample_rate > 0 ? samples.size() / sample_rate : 0; }
};

enum class BeatSource { kMusic, kMotion, kFile, kUser, kSynth };
const char* beat_source_name(BeatSource source);

// Beat times with a per-beat confidence in [0, 1].
struct BeatGrid {
  std::vector<double> times_s;     // increasing
  std::vector<double> confidence;  // same length as times_s
  double tempo_bpm = 0;
  BeatSource source = BeatSource::kMusic;
};

// A user's fix of the body mapping (core/body/read_mapping_json.h reads it from a small JSON file).
struct MappingOverride {
  // keypoint name (core/body/humanoid_keypoints.h: "left elbow", ...) → the file's label for it
  std::vector<std::pair<std::string, std::string>> parts;
  double scale = 0;  // factor on the reader's metres; 0: from the rig's proportions
};

// One performer's motion as read from a file: markers (or virtual markers at joints).
struct Take {
  MatrixRXf positions;              // #frames by 3·#markers (x, y, z per marker), metres, Z up, float
  ValidityRX valid;                 // #frames by #markers, 1 where the sample was measured
  double fps = 0;                   // frames per second
  bool fps_assumed = false;         // the file gives no rate: fps is the reader's default
  std::vector<std::string> labels;  // #markers, as in the file (prefix included)
  std::string format;               // "c3d", "trc", "bvh", "amc", "skeleton-json", "keypose-json", ...
  std::string source_unit = "m";    // the file's length unit before conversion
  char source_up_axis = 'z';        // the file's up axis before conversion to Z-up
  std::string subject;              // performer name if the file gives one
  std::vector<std::string> warnings;
  std::vector<int> parents;  // #markers: a joint's parent joint index (-1 a root); empty when no hierarchy
  MappingOverride mapping_override;  // the user's fix of how this rig maps onto the body (none by default)
  int frame_count() const { return static_cast<int>(positions.rows()); }
  int marker_count() const { return static_cast<int>(labels.size()); }
  double duration_s() const { return fps > 0 ? frame_count() / fps : 0; }
};

// How a take was mapped onto the body model: what a person needs to trust (or fix) it.
struct BodyMapping {
  std::string rig;                   // "Mixamo", "Plug-in Gait markers", ... ("" when not recognised)
  std::vector<std::string> parts;    // body parts ("left knee", or the body marker "LKNE" for marker sets)
  std::vector<std::string> sources;  // the file's label mapped to each part ("" when none)
  std::vector<double> confidence;    // 0..1 per part: 1 a name match, lower for the hierarchy's guesses
  std::vector<std::string> missing;  // body markers (or parts) the file lacks, in words a person reads
  std::vector<std::string> analyses_unavailable;  // e.g. "normalisation (no trunk markers)"
  double height_m = 0;          // standing height estimated from the rig's proportions (first frames)
  double scale = 1;             // factor applied to the reader's metres (1: none)
  std::string scale_basis;      // why the scale was chosen
  bool turned_upright = false;  // the take was rotated so that the head is above the feet
};

// A take mapped onto the 33-marker body model: columns in body-model order.
struct BodyMotion {
  MatrixRXf positions;     // #frames by 3·33, metres, Z up, float (as a take's)
  ValidityRX found;        // 1 by 33: 1 where the source had (or derived) this marker
  ValidityRX synthesized;  // 1 by 33: 1 where the marker was synthesised from others
  double fps = 0;
  double filled_share = 0;  // share of samples filled by gap interpolation
  std::vector<std::string> warnings;
  BodyMapping mapping;
};

}  // namespace keypose
