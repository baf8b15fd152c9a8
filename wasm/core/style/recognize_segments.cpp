#include "core/style/recognize_segments.h"

#include <algorithm>
#include <chrono>
#include <string>
#include <utility>

#include "core/style/nearest_neighbour.h"
#include "core/style/recognize_alien.h"

namespace keypose {
namespace {

constexpr const char* kName = "recognize_segments: ";

std::vector<StyleSample> samples_with_role(const std::vector<StyleSegment>& segments, SegmentRole role) {
  std::vector<StyleSample> out;
  for (const StyleSegment& s : segments)
    if (s.role == role && s.person) out.push_back({s.vector, *s.person, s.task});
  return out;
}

// The probe counts of one mode: every segment's row (truth, or "new" for a truth the model has not seen)
// and column (prediction, or "new"), and the accuracies.
void count_probes(const std::vector<StyleSegment>& segments, bool alien, ModeRecognition& mode) {
  const int known = static_cast<int>(mode.labels.size());
  bool with_new = alien;
  for (size_t i = 0; i < segments.size(); ++i)
    with_new |=
        segments[i].role == SegmentRole::kProbe && mode.segments[i].truth && !mode.segments[i].truth_in_model;
  const int size = known + (with_new ? 1 : 0);
  mode.confusion.labels = mode.labels;
  if (with_new) mode.confusion.labels.push_back("new");
  mode.confusion.counts.assign(static_cast<size_t>(size) * size, 0);
  for (size_t i = 0; i < segments.size(); ++i) {
    const SegmentRecognition& r = mode.segments[i];
    if (segments[i].role != SegmentRole::kProbe || !r.truth) continue;
    const auto found = std::find(mode.labels.begin(), mode.labels.end(), *r.truth);
    const int row = static_cast<int>(found - mode.labels.begin());  // `known` ("new") when unseen
    const int column = r.predicted >= 0 ? r.predicted : known;
    ++mode.confusion.counts[static_cast<size_t>(row) * size + column];
    ++mode.probes;
    mode.correct += *r.correct;
    mode.nearest_neighbour_correct += r.nearest_neighbour_correct;
  }
}

Result<ModeRecognition> recognize_mode(const TensorModel& model, StyleMode mode,
                                       const std::vector<StyleSegment>& segments,
                                       const std::vector<StyleSample>& validation,
                                       const StyleOptions& options) {
  ModeRecognition out;
  out.mode = mode;
  out.labels = model.labels(mode);
  out.threshold_share = options.threshold_share(mode);
  AlienOptions alien_options;
  alien_options.threshold_share = out.threshold_share;
  alien_options.recognition = options.recognition;
  if (options.alien) {
    auto trained = trained_variation(model, mode, validation, options.recognition, options.trained_statistic);
    if (!trained)
      return make_error(
          trained.error().code,
          kName + trained.error().message + " (alien recognition needs a second cycle of every category)");
    out.trained = std::move(trained).value();
  }
  for (const StyleSegment& s : segments) {
    SegmentRecognition r;
    const auto start = std::chrono::steady_clock::now();
    auto known = recognize_known(model, mode, s.vector, options.recognition);
    if (!known) return known.error();
    r.known = std::move(known).value();
    r.predicted = r.known.predicted;
    if (options.alien) {
      auto alien = recognize_alien(model, mode, s.vector, out.trained, alien_options);
      if (!alien) return alien.error();
      r.predicted = alien->predicted;
      r.new_category = alien->new_category;
      r.alien = std::move(alien).value();
    }
    out.milliseconds +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    auto nn = nearest_neighbour(model, mode, s.vector);
    if (!nn) return nn.error();
    r.nearest_neighbour = nn->predicted;
    r.truth = s.truth(mode);
    if (r.truth) {
      r.truth_in_model = std::find(out.labels.begin(), out.labels.end(), *r.truth) != out.labels.end();
      r.correct = r.truth_in_model ? r.predicted >= 0 && out.labels[r.predicted] == *r.truth : r.new_category;
      r.nearest_neighbour_correct = out.labels[r.nearest_neighbour] == *r.truth;
    }
    out.segments.push_back(std::move(r));
  }
  count_probes(segments, options.alien, out);
  return out;
}

}  // namespace

Result<StyleRecognition> recognize_segments(std::vector<StyleSegment> segments, const StyleOptions& options) {
  for (const StyleMode mode : {kTaskMode, kPeopleMode}) {
    const double f = options.threshold_share(mode);
    if (!(f >= 0 && f < 1))
      return make_error(ErrorCode::kInvalidArgument,
                        std::string(kName) + "the " + (mode == kTaskMode ? "task" : "person") +
                            " threshold share (epsilon) " + std::to_string(f) + " is outside [0, 1)");
  }
  for (size_t i = 0; i < segments.size(); ++i)
    if (segments[i].role == SegmentRole::kTrain && (!segments[i].person || segments[i].task.empty()))
      return make_error(ErrorCode::kInvalidArgument, kName + std::string("training segment ") +
                                                         std::to_string(i) + " needs a person and a task");
  const std::vector<StyleSample> train = samples_with_role(segments, SegmentRole::kTrain);
  if (train.empty())
    return make_error(ErrorCode::kNotEnoughData, std::string(kName) + "no segment to train on");
  auto model = build_tensor_model(train, options.model);
  if (!model)
    return make_error(model.error().code, kName + std::string("the model: ") + model.error().message);

  StyleRecognition out;
  const std::vector<StyleSample> validation = samples_with_role(segments, SegmentRole::kValidation);
  out.validation_segments = static_cast<int>(validation.size());
  double milliseconds = 0;
  for (const StyleMode mode : {kTaskMode, kPeopleMode}) {
    if (!(mode == kTaskMode ? options.recognize_tasks : options.recognize_people)) continue;
    auto recognized = recognize_mode(*model, mode, segments, validation, options);
    if (!recognized) return recognized.error();
    milliseconds += recognized->milliseconds;
    (mode == kTaskMode ? out.task : out.person) = std::move(recognized).value();
  }
  out.recognition_ms = segments.empty() ? 0 : milliseconds / segments.size();
  out.filled_cells = model->filled_cells;
  out.model = std::move(model).value();
  out.segments = std::move(segments);
  return out;
}

}  // namespace keypose
