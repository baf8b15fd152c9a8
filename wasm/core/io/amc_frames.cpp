// The AMC frames: header keywords (:DEGREES / :RADIANS), then per frame its number on a line and one line per
// bone, "<bone> <one value per dof>", the values stored in the skeleton's frame layout.
#include <cmath>

#include "core/io/asf_amc_sections.h"
#include "core/io/text.h"
#include "core/io/tokenize_lines.h"

namespace keypose::asf_amc {

namespace {

class AmcReader {
 public:
  explicit AmcReader(const Skeleton& asf) : asf_(asf) { out_.degrees = asf.degrees; }

  std::optional<Error> line(const TokenLine& line);
  Result<AmcFrames> finish();

 private:
  std::optional<Error> frame_number(const TokenLine& line, double number);
  std::optional<Error> bone_values(const TokenLine& line);
  std::string dofs_text(int bone) const;
  void close_frame();

  const Skeleton& asf_;
  AmcFrames out_;
  std::vector<std::uint8_t> seen_;  // which bones the current frame gave (the root last)
  int last_number_ = 0;
};

std::optional<Error> AmcReader::line(const TokenLine& line) {
  const std::string_view first = line.tokens[0];
  if (first[0] == ':') {
    const std::string key = to_lower(first);
    if (key == ":degrees") out_.degrees = true;
    if (key == ":radians") out_.degrees = false;
    return std::nullopt;
  }
  double number = 0;
  if (line.tokens.size() == 1 && parse_finite_double(first, number)) return frame_number(line, number);
  if (out_.frames == 0)
    return amc_error(line.number, "'" + std::string(first) + "' before the first frame number");
  return bone_values(line);
}

// Counts the bones the frame just read left out.
void AmcReader::close_frame() {
  if (out_.frames == 0) return;
  for (std::size_t b = 0; b < asf_.bones.size(); ++b)
    out_.missing_bones += !seen_[b] && !asf_.bones[b].dofs.empty();
  out_.missing_bones += !seen_[asf_.bones.size()];
}

std::optional<Error> AmcReader::frame_number(const TokenLine& line, double number) {
  const std::string text(line.tokens[0]);
  if (number != std::floor(number)) return amc_error(line.number, "frame number '" + text + "' is not whole");
  if (out_.frames > 0 && number <= last_number_)
    return amc_error(line.number,
                     "frame number " + text + " does not follow " + std::to_string(last_number_));
  if (out_.frames > 0 && number != last_number_ + 1) out_.gaps = true;
  close_frame();
  const int value_count = asf_.value_count;
  if (static_cast<std::size_t>(out_.frames + 1) * value_count > kMaxValues)
    return make_error(ErrorCode::kTooLarge, "AMC: too many frames");
  last_number_ = static_cast<int>(number);
  ++out_.frames;
  out_.values.resize(static_cast<std::size_t>(out_.frames) * value_count, 0.0);
  seen_.assign(asf_.bones.size() + 1, 0);
  return std::nullopt;
}

std::string AmcReader::dofs_text(int bone) const {
  const std::vector<Dof>& dofs =
      bone == static_cast<int>(asf_.bones.size()) ? asf_.root_order : asf_.bones[bone].dofs;
  std::string text;
  for (Dof d : dofs) text += std::string(text.empty() ? "" : " ") + dof_name(d);
  return text;
}

std::optional<Error> AmcReader::bone_values(const TokenLine& line) {
  const std::string name(line.tokens[0]);
  const std::string frame = std::to_string(last_number_);
  int bone = static_cast<int>(asf_.bones.size());  // the root
  std::size_t expected = asf_.root_order.size();
  int offset = 0;
  if (name != "root") {
    auto it = asf_.by_name.find(name);
    if (it == asf_.by_name.end())
      return amc_error(line.number, "unknown bone '" + name + "' in frame " + frame + " (not in the ASF)");
    bone = it->second;
    expected = asf_.bones[bone].dofs.size();
    offset = asf_.bones[bone].first_value;
  }
  if (line.tokens.size() - 1 != expected)
    return amc_error(line.number, "bone '" + name + "' has " + std::to_string(expected) +
                                      " degrees of freedom (" + dofs_text(bone) + "), frame " + frame +
                                      " gives " + std::to_string(line.tokens.size() - 1) + " values");
  if (seen_[bone]) return amc_error(line.number, "bone '" + name + "' given twice in frame " + frame);
  seen_[bone] = 1;
  double* row = out_.values.data() + static_cast<std::size_t>(out_.frames - 1) * asf_.value_count + offset;
  for (std::size_t k = 0; k < expected; ++k)
    if (!parse_finite_double(line.tokens[k + 1], row[k]))
      return amc_error(line.number, "value " + std::to_string(k + 1) + " of bone '" + name + "' in frame " +
                                        frame + " is not a finite number ('" +
                                        std::string(line.tokens[k + 1]) + "')");
  return std::nullopt;
}

Result<AmcFrames> AmcReader::finish() {
  close_frame();
  if (out_.frames == 0) return make_error(ErrorCode::kEmptyInput, "AMC: no frames");
  return std::move(out_);
}

}  // namespace

Result<AmcFrames> read_amc_frames(std::string_view text, const Skeleton& skeleton) {
  AmcReader reader(skeleton);
  for (const TokenLine& line : tokenize_lines(text, '#'))
    if (auto error = reader.line(line)) return *error;
  return reader.finish();
}

}  // namespace keypose::asf_amc
