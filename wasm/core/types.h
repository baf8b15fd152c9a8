// The data that flows between the stages of the pipeline (see docs/architecture.md).
// Units travel with the data: seconds as double, a rate with its samples or frames, positions in metres.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace keypose {

// Frame-major storage so that one frame is contiguous (and copies straight into a JS Float32Array).
using MatrixRX = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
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

// One performer's motion as read from a file: markers (or virtual markers at joints).
struct Take {
  MatrixRX positions;               // #frames by 3·#markers (x, y, z per marker), metres, Z up
  ValidityRX valid;                 // #frames by #markers, 1 where the sample was measured
  double fps = 0;                   // frames per second
  std::vector<std::string> labels;  // #markers, as in the file (prefix included)
  std::string format;               // "c3d", "trc", "bvh", "amc", "skeleton-json", "keypose-json", ...
  std::string source_unit = "m";    // the file's length unit before conversion
  char source_up_axis = 'z';        // the file's up axis before conversion to Z-up
  std::string subject;              // performer name if the file gives one
  std::vector<std::string> warnings;
  int frame_count() const { return static_cast<int>(positions.rows()); }
  int marker_count() const { return static_cast<int>(labels.size()); }
  double duration_s() const { return fps > 0 ? frame_count() / fps : 0; }
};

// A take mapped onto the 33-marker body model: columns in body-model order.
struct BodyMotion {
  MatrixRX positions;      // #frames by 3·33, metres, Z up
  ValidityRX found;        // 1 by 33: 1 where the source had (or derived) this marker
  ValidityRX synthesized;  // 1 by 33: 1 where the marker was synthesised from others
  double fps = 0;
  double filled_share = 0;  // share of samples filled by gap interpolation
  std::vector<std::string> warnings;
};

}  // namespace keypose
