// Numbered segment clusters found by their labels (HIP1…, Skeleton_LThigh2, LSK3), with their centres.
#include "core/body/segment_clusters.h"

#include <cctype>

#include <Eigen/Geometry>

#include "core/body/body_model.h"
#include "core/body/marker_set_aliases.h"

namespace keypose::segment_clusters {

const char* const kSegmentNames[kSegments] = {"pelvis",  "thorax", "head",  "shoulder", "upper-arm",
                                              "forearm", "hand",   "thigh", "shank",    "foot"};
const char* const kSideLetters[3] = {"", "L", "R"};

namespace {

int segment_of(const std::string& word) {
  static const std::map<std::string, int> kWords = {
      {"HIP", kPelvis},        {"HIPS", kPelvis},   {"PV", kPelvis},       {"PELVIS", kPelvis},
      {"PEL", kPelvis},        {"WAIST", kPelvis},  {"CHEST", kThorax},    {"TORSO", kThorax},
      {"TRUNK", kThorax},      {"THORAX", kThorax}, {"BACK", kThorax},     {"HEAD", kHead},
      {"SHOULDER", kShoulder}, {"SHO", kShoulder},  {"UARM", kUpperArm},   {"UPPERARM", kUpperArm},
      {"UA", kUpperArm},       {"FARM", kForearm},  {"FOREARM", kForearm}, {"FA", kForearm},
      {"HAND", kHand},         {"THIGH", kThigh},   {"TH", kThigh},        {"SHIN", kShank},
      {"SHANK", kShank},       {"SK", kShank},      {"FOOT", kFoot},       {"FT", kFoot}};
  const auto it = kWords.find(word);
  return it == kWords.end() ? -1 : it->second;
}

}  // namespace

std::pair<int, int> cluster_of(const std::string& label) {
  const std::string name = marker_base_name(label);
  std::size_t end = name.size();
  while (end > 0 && std::isdigit(static_cast<unsigned char>(name[end - 1]))) --end;
  if (end == name.size()) return {-1, kNone};  // no number: a named landmark, not a cluster marker
  while (end > 0 && (name[end - 1] == '_' || name[end - 1] == '-')) --end;
  const std::string stem = name.substr(0, end);
  if (const int s = segment_of(stem); s >= 0 && s < kFirstSided) return {s, kNone};
  for (const auto& [prefix, side] :
       {std::pair<const char*, int>{"LEFT", kLeft}, {"RIGHT", kRight}, {"L", kLeft}, {"R", kRight}}) {
    const std::string p = prefix;
    if (stem.rfind(p, 0) != 0) continue;
    std::string rest = stem.substr(p.size());
    if (!rest.empty() && rest[0] == '_') rest.erase(0, 1);
    if (const int s = segment_of(rest); s >= 0) return {s, s < kFirstSided ? kNone : side};
  }
  return {-1, kNone};
}

SegmentClusters find_segment_clusters(const Take& take) {
  SegmentClusters out;
  for (int m = 0; m < take.marker_count(); ++m) {
    const auto [segment, side] = cluster_of(take.labels[m]);
    if (segment < 0) continue;
    ++out.markers;
    Cluster& c = out.by_key[3 * segment + side];
    c.markers.push_back(m);
    c.labels += (c.labels.empty() ? "" : ", ") + take.labels[m];
    const std::string& l = take.labels[m];
    const auto colon = l.find_last_of(':');
    out.optitrack |= l.compare(colon == std::string::npos ? 0 : colon + 1, 8, "Skeleton") == 0;
  }
  const Eigen::Index frames = take.positions.rows();
  const bool have_valid = take.valid.rows() == frames;
  for (auto& [key, c] : out.by_key) {
    c.centre = MatrixRX::Zero(frames, 3);
    c.valid.assign(frames, 1);
    for (Eigen::Index t = 0; t < frames; ++t) {
      for (int m : c.markers) {
        c.centre.row(t) += take.positions.block<1, 3>(t, 3 * m).cast<double>();
        if (have_valid && !take.valid(t, m)) c.valid[t] = 0;
      }
      c.centre.row(t) /= static_cast<double>(c.markers.size());
    }
  }
  return out;
}

Vec marker_at(const Take& take, int marker, Eigen::Index t) {
  return Vec(take.positions.block<1, 3>(t, 3 * marker).transpose().cast<double>());
}

Vec rest(const char* name) {
  const BodyModel& model = body_model();
  return model.markers[model.index_of(name)].rest;
}

Vec rest_mean(std::initializer_list<const char*> names) {
  Vec sum = Vec::Zero();
  for (const char* n : names) sum += rest(n);
  return Vec(sum / static_cast<double>(names.size()));
}

Eigen::Matrix3d frame_of(const Vec& right, const Vec& up) {
  const Vec z = up.normalized();
  const Vec x = (right - right.dot(z) * z).normalized();
  Eigen::Matrix3d axes;
  axes << x, z.cross(x), z;
  return axes;
}

Landmarks::Landmarks(Eigen::Index frames) : frames_(frames) {
  list_.reserve(2 * kBodyMarkerCount);  // no reallocation: references returned by add() stay valid
}

Landmark& Landmarks::add(const std::string& name, const std::string& source) {
  list_.push_back({name, MatrixRX::Zero(frames_, 3), std::vector<char>(frames_, 0), source});
  return list_.back();
}

Landmark& Landmarks::push(Landmark landmark) {
  list_.push_back(std::move(landmark));
  return list_.back();
}

Landmark* Landmarks::find(const std::string& name) {
  for (auto& l : list_)
    if (l.name == name) return &l;
  return nullptr;
}

}  // namespace keypose::segment_clusters
