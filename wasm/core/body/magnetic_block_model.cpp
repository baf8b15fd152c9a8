#include "core/body/magnetic_block_model.h"

#include <cassert>
#include <cmath>
#include <vector>

#include <Eigen/Geometry>

namespace keypose {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegrees = 180.0 / kPi;

// Tables C.4–C.5: marker, its block, X_L in inches. RKNE, LKNE, RHEE and LHEE are not in the tables: they are
// the markers the knee and foot sensors sit on (the 29 tabled markers and these 4 are the 33 of the model).
struct TableRow {
  const char* marker;
  const char* sensor;
  double x, y, z;
};
constexpr TableRow kTable[kBodyMarkerCount] = {
    {"LFWT", "waist", -2.6, -5.5, 7.2},      {"RFWT", "waist", -4.0, 5.0, 7.2},
    {"LBWT", "waist", -2.6, -5.5, 0.0},      {"RBWT", "waist", -4.0, 5.0, 0.0},
    {"STRN", "chest", 6.5, 0.0, 1.8},        {"T10", "chest", 2.4, 0.0, 10.5},
    {"CLAV", "chest", -4.7, 0.0, -1.3},      {"C7", "chest", -6.0, 0.0, 4.2},
    {"RSHO", "chest", -6.5, 6.0, 1.5},       {"LSHO", "chest", -6.5, -6.0, 1.5},
    {"RELB", "right_elbow", 2.6, 0.0, 0.0},  {"RWRA", "right_wrist", -1.0, -2.0, 0.0},
    {"RWRB", "right_wrist", -1.0, 2.0, 0.0}, {"RFIN", "right_wrist", 3.0, 0.0, 0.0},
    {"LELB", "left_elbow", 2.6, 0.0, 0.0},   {"LWRA", "left_wrist", -1.0, 2.0, 0.0},
    {"LWRB", "left_wrist", -1.0, -2.0, 0.0}, {"LFIN", "left_wrist", 3.0, 0.0, 0.0},
    {"LFHD", "head", 0.5, -3.2, 5.7},        {"RFHD", "head", 0.5, 3.2, 5.7},
    {"RBHD", "head", 0.5, 3.2, 0.0},         {"LBHD", "head", 0.5, -3.2, 0.0},
    {"RANK", "right_foot", -3.0, -2.0, 0.0}, {"RTOE", "right_foot", -2.0, -7.0, 2.0},
    {"RMT5", "right_foot", -2.0, -6.5, 0.0}, {"LTHI", "left_knee", -3.5, -2.4, 2.3},
    {"LANK", "left_foot", -3.0, 2.0, 0.0},   {"LTOE", "left_foot", -2.0, 7.0, 2.0},
    {"LMT5", "left_foot", -2.0, 6.5, 0.0},   {"RKNE", "right_knee", 0.0, 0.0, 0.0},
    {"LKNE", "left_knee", 0.0, 0.0, 0.0},    {"RHEE", "right_foot", 0.0, 0.0, 0.0},
    {"LHEE", "left_foot", 0.0, 0.0, 0.0},
};

// How the inverse helper builds a block's frame from markers: a local axis (0 = x, 1 = y, 2 = z) along the
// direction from the mean of `from` to the mean of `to`.
struct AxisRule {
  int axis;
  std::vector<const char*> from, to;
};
struct FrameRule {
  const char* sensor;
  std::vector<const char*> origin;
  AxisRule primary;                 // taken exactly
  std::vector<AxisRule> secondary;  // the first not (nearly) parallel to the primary is used
};

// Trunk and head blocks: x up, y to the performer's right, z forward (the sign pattern of the waist rows of
// Table C.4). Limb blocks: x along the limb, distally.
// Fallbacks when the limb is straight: the trunk's left-to-right direction.
const std::vector<const char*> kLeftWaist = {"LFWT", "LBWT"}, kRightWaist = {"RFWT", "RBWT"};
const std::vector<const char*> kLeftShoulder = {"LSHO"}, kRightShoulder = {"RSHO"};

const std::vector<FrameRule>& frame_rules() {
  static const std::vector<FrameRule> rules = {
      {"waist", {"LBWT", "RBWT"}, {1, kLeftWaist, kRightWaist}, {{2, {"LBWT", "RBWT"}, {"LFWT", "RFWT"}}}},
      {"chest",
       {"C7", "T10", "CLAV", "STRN"},
       {0, {"T10", "STRN"}, {"C7", "CLAV"}},
       {{2, {"C7", "T10"}, {"CLAV", "STRN"}}, {1, kLeftShoulder, kRightShoulder}}},
      {"head",
       {"LFHD", "RFHD", "LBHD", "RBHD"},
       {1, {"LFHD", "LBHD"}, {"RFHD", "RBHD"}},
       {{2, {"LBHD", "RBHD"}, {"LFHD", "RFHD"}}}},
      {"right_elbow",
       {"RELB"},
       {0, {"RSHO"}, {"RELB"}},
       {{2, {"RELB"}, {"RWRA", "RWRB"}}, {1, {"RWRA"}, {"RWRB"}}, {1, kLeftShoulder, kRightShoulder}}},
      {"right_wrist",
       {"RWRA", "RWRB"},
       {1, {"RWRA"}, {"RWRB"}},
       {{0, {"RWRA", "RWRB"}, {"RFIN"}}, {0, {"RELB"}, {"RWRA", "RWRB"}}}},
      {"left_elbow",
       {"LELB"},
       {0, {"LSHO"}, {"LELB"}},
       {{2, {"LELB"}, {"LWRA", "LWRB"}}, {1, {"LWRB"}, {"LWRA"}}, {1, kLeftShoulder, kRightShoulder}}},
      {"left_wrist",
       {"LWRA", "LWRB"},
       {1, {"LWRB"}, {"LWRA"}},
       {{0, {"LWRA", "LWRB"}, {"LFIN"}}, {0, {"LELB"}, {"LWRA", "LWRB"}}}},
      {"right_knee",
       {"RKNE"},
       {0, {"RFWT"}, {"RKNE"}},
       {{2, {"RKNE"}, {"RANK"}}, {2, {"RHEE"}, {"RTOE"}}, {1, kLeftWaist, kRightWaist}}},
      {"left_knee",
       {"LKNE"},
       {0, {"LFWT"}, {"LKNE"}},
       {{1, {"LKNE"}, {"LTHI"}}, {2, {"LKNE"}, {"LANK"}}, {1, kLeftWaist, kRightWaist}}},
      {"right_foot",
       {"RHEE"},
       {0, {"RHEE"}, {"RTOE"}},
       {{2, {"RHEE"}, {"RANK"}}, {1, {"RHEE"}, {"RMT5"}}, {1, kLeftWaist, kRightWaist}}},
      {"left_foot",
       {"LHEE"},
       {0, {"LHEE"}, {"LTOE"}},
       {{2, {"LHEE"}, {"LANK"}}, {1, {"LHEE"}, {"LMT5"}}, {1, kLeftWaist, kRightWaist}}},
  };
  return rules;
}

int marker_index(const char* name) {
  const int i = body_model().index_of(name);
  assert(i >= 0 && "the block model names a marker the body model lacks");
  return i;
}

Eigen::Vector3d mean_of(const MatrixRX& positions, Eigen::Index frame,
                        const std::vector<const char*>& names) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const char* n : names) sum += positions.block<1, 3>(frame, 3 * marker_index(n)).transpose();
  return sum / static_cast<double>(names.size());
}

// Below this sine of the angle between the primary and a secondary direction, the secondary is not used.
constexpr double kMinSine = 0.1;

}  // namespace

const std::array<std::string, kMagneticSensorCount>& magnetic_sensor_names() {
  static const std::array<std::string, kMagneticSensorCount> names = {
      "waist",      "chest",      "head",      "right_elbow", "right_wrist", "left_elbow",
      "left_wrist", "right_knee", "left_knee", "right_foot",  "left_foot"};
  return names;
}

int magnetic_sensor_index(const std::string& name) {
  const auto& names = magnetic_sensor_names();
  for (int i = 0; i < kMagneticSensorCount; ++i)
    if (names[i] == name) return i;
  return -1;
}

const MagneticBlockModel& table_block_model() {
  static const MagneticBlockModel model = [] {
    MagneticBlockModel m;
    for (const TableRow& row : kTable) {
      const int b = marker_index(row.marker);
      m.sensor[b] = magnetic_sensor_index(row.sensor);
      assert(m.sensor[b] >= 0);
      m.offset_in[b] = Eigen::Vector3d(row.x, row.y, row.z);
    }
    double head = 0;
    for (const char* n : {"LFHD", "RFHD", "LBHD", "RBHD"})
      head += body_model().markers[marker_index(n)].rest.z();
    m.reference_height_m = head / 4;
    return m;
  }();
  return model;
}

Eigen::Matrix3d rotation_from_euler_deg(double alpha, double beta, double gamma) {
  const Eigen::Matrix3d rz = Eigen::AngleAxisd(gamma / kDegrees, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d ry = Eigen::AngleAxisd(beta / kDegrees, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d rx = Eigen::AngleAxisd(alpha / kDegrees, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return rz * ry * rx;
}

Eigen::Vector3d euler_deg_from_rotation(const Eigen::Matrix3d& r) {
  // R = Rz Ry Rx: r(2,0) = -sin β, r(2,1) = cos β sin α, r(2,2) = cos β cos α, r(1,0) = sin γ cos β,
  // r(0,0) = cos γ cos β.
  const double cos_beta = std::hypot(r(0, 0), r(1, 0));
  const double beta = std::atan2(-r(2, 0), cos_beta);
  double alpha, gamma;
  if (cos_beta > 1e-9) {
    alpha = std::atan2(r(2, 1), r(2, 2));
    gamma = std::atan2(r(1, 0), r(0, 0));
  } else {  // gimbal lock: only α ∓ γ is defined; γ = 0
    gamma = 0;
    alpha = std::atan2(-r(1, 2), r(1, 1));
  }
  return Eigen::Vector3d(alpha, beta, gamma) * kDegrees;
}

MagneticMarkers convert_sensors_to_markers(const SensorPoses& poses, const MagneticBlockModel& model,
                                           double tpose_height_m) {
  assert(tpose_height_m > 0 && model.reference_height_m > 0);
  const Eigen::Index frames = poses.positions.rows();
  assert(poses.positions.cols() == 3 * kMagneticSensorCount && poses.euler_deg.rows() == frames &&
         poses.valid.rows() == frames);
  const double scale = kMetresPerInch * tpose_height_m / model.reference_height_m;
  MagneticMarkers out;
  out.positions = MatrixRX::Zero(frames, 3 * kBodyMarkerCount);
  out.valid = ValidityRX::Zero(frames, kBodyMarkerCount);
  for (Eigen::Index f = 0; f < frames; ++f) {
    std::array<Eigen::Matrix3d, kMagneticSensorCount> rotations;
    for (int s = 0; s < kMagneticSensorCount; ++s)
      rotations[s] = rotation_from_euler_deg(poses.euler_deg(f, 3 * s), poses.euler_deg(f, 3 * s + 1),
                                             poses.euler_deg(f, 3 * s + 2));
    for (int b = 0; b < kBodyMarkerCount; ++b) {
      const int s = model.sensor[b];
      if (!poses.valid(f, s)) continue;
      const Eigen::Vector3d p = poses.positions.block<1, 3>(f, 3 * s).transpose();
      out.positions.block<1, 3>(f, 3 * b) = (p + scale * (rotations[s] * model.offset_in[b])).transpose();
      out.valid(f, b) = 1;
    }
  }
  return out;
}

SensorPoses derive_sensor_poses(const MatrixRX& body_positions) {
  assert(body_positions.cols() == 3 * kBodyMarkerCount);
  const Eigen::Index frames = body_positions.rows();
  SensorPoses poses;
  poses.positions = MatrixRX::Zero(frames, 3 * kMagneticSensorCount);
  poses.euler_deg = MatrixRX::Zero(frames, 3 * kMagneticSensorCount);
  poses.valid = ValidityRX::Zero(frames, kMagneticSensorCount);
  for (const FrameRule& rule : frame_rules()) {
    const int s = magnetic_sensor_index(rule.sensor);
    for (Eigen::Index f = 0; f < frames; ++f) {
      const Eigen::Vector3d primary =
          mean_of(body_positions, f, rule.primary.to) - mean_of(body_positions, f, rule.primary.from);
      if (!(primary.norm() > 1e-9) || !primary.allFinite()) continue;
      std::array<Eigen::Vector3d, 3> axes;
      axes[rule.primary.axis] = primary.normalized();
      bool built = false;
      for (const AxisRule& second : rule.secondary) {
        const Eigen::Vector3d v =
            mean_of(body_positions, f, second.to) - mean_of(body_positions, f, second.from);
        if (!(v.norm() > 1e-9) || axes[rule.primary.axis].cross(v).norm() < kMinSine * v.norm()) continue;
        axes[second.axis] = (v - v.dot(axes[rule.primary.axis]) * axes[rule.primary.axis]).normalized();
        const int third = 3 - rule.primary.axis - second.axis;
        axes[third] = axes[(third + 1) % 3].cross(axes[(third + 2) % 3]);
        built = true;
        break;
      }
      if (!built) continue;
      Eigen::Matrix3d r;
      r << axes[0], axes[1], axes[2];
      poses.positions.block<1, 3>(f, 3 * s) = mean_of(body_positions, f, rule.origin).transpose();
      poses.euler_deg.block<1, 3>(f, 3 * s) = euler_deg_from_rotation(r).transpose();
      poses.valid(f, s) = 1;
    }
  }
  return poses;
}

MagneticBlockModel measure_block_model(const MatrixRX& body_positions, const SensorPoses& poses,
                                       double tpose_height_m) {
  MagneticBlockModel model = table_block_model();
  model.reference_height_m = tpose_height_m;
  for (int b = 0; b < kBodyMarkerCount; ++b) {
    const int s = model.sensor[b];
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int count = 0;
    for (Eigen::Index f = 0; f < body_positions.rows(); ++f) {
      if (!poses.valid(f, s)) continue;
      const Eigen::Matrix3d r = rotation_from_euler_deg(
          poses.euler_deg(f, 3 * s), poses.euler_deg(f, 3 * s + 1), poses.euler_deg(f, 3 * s + 2));
      const Eigen::Vector3d x = body_positions.block<1, 3>(f, 3 * b).transpose();
      sum += r.transpose() * (x - poses.positions.block<1, 3>(f, 3 * s).transpose());
      ++count;
    }
    model.offset_in[b] = count > 0 ? Eigen::Vector3d(sum / count / kMetresPerInch) : Eigen::Vector3d::Zero();
  }
  return model;
}

double head_height(const MatrixRX& body_positions, int frame) {
  double sum = 0;
  for (const char* n : {"LFHD", "RFHD", "LBHD", "RBHD"})
    sum += body_positions(frame, 3 * marker_index(n) + 2);
  return sum / 4;
}

}  // namespace keypose
