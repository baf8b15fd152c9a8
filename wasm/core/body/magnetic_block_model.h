// The block model of the method's appendix B: 11 magnetic sensors (Ascension Motion Star), each the origin of
// a block's local frame, and the 33 body-model markers placed on the blocks by per-marker offsets (Tables
// C.4–C.5).
//
// A marker of block b: X_G = p_b + s · R_b · X_L (eq. B.2), R_b = Rz(γ)·Ry(β)·Rx(α) from the sensor's Euler
// angles (eqs. B.3–B.5), X_L the marker's offset in inches (as the tables give it) and s = 0.0254 m/in times
// the proportion (performer's T-pose height / the height the offsets were measured for).
//
// Blocks and the markers they carry (the four markers the tables leave out sit on their sensor, offset 0):
//   waist: LFWT RFWT LBWT RBWT          chest: STRN T10 CLAV C7 RSHO LSHO      head: LFHD RFHD RBHD LBHD
//   right_elbow: RELB   right_wrist: RWRA RWRB RFIN    left_elbow: LELB   left_wrist: LWRA LWRB LFIN
//   right_knee: RKNE    left_knee: LKNE LTHI    right_foot: RHEE RANK RTOE RMT5    left_foot: LHEE LANK LTOE
//   LMT5
#pragma once

#include <array>
#include <string>

#include <Eigen/Core>

#include "core/body/body_model.h"
#include "core/types.h"

namespace keypose {

constexpr int kMagneticSensorCount = 11;
constexpr double kMetresPerInch = 0.0254;

// The sensor (block) names, in the order of every per-sensor array below and of the CSV columns.
const std::array<std::string, kMagneticSensorCount>& magnetic_sensor_names();

// -1 when the name is not a sensor.
int magnetic_sensor_index(const std::string& name);

struct MagneticBlockModel {
  std::array<int, kBodyMarkerCount> sensor{};                 // per body marker: the block that carries it
  std::array<Eigen::Vector3d, kBodyMarkerCount> offset_in{};  // per body marker: X_L in inches
  // The T-pose height (mean height of the four head markers above the floor) the offsets were measured for.
  double reference_height_m = 0;
};

// Tables C.4–C.5 (the Kokiri-theodori performer). The dissertation does not print that performer's height:
// reference_height_m is the body model's rest-pose head height (shared/body-model.json), a decision.
const MagneticBlockModel& table_block_model();

// R = Rz(γ)·Ry(β)·Rx(α), angles in degrees (eqs. B.3–B.5).
Eigen::Matrix3d rotation_from_euler_deg(double alpha, double beta, double gamma);
// The inverse: (α, β, γ) in degrees, β in [-90, 90]; at β = ±90° γ is set to 0.
Eigen::Vector3d euler_deg_from_rotation(const Eigen::Matrix3d& r);

// Per-frame poses of the 11 sensors in the core's frame (metres, Z up).
struct SensorPoses {
  MatrixRX positions;  // #frames by 3·11: x, y, z of each sensor
  MatrixRX euler_deg;  // #frames by 3·11: α, β, γ of each sensor, degrees
  ValidityRX valid;    // #frames by 11
};

struct MagneticMarkers {
  MatrixRX positions;  // #frames by 3·33, body-model order, metres, Z up (0 where not valid)
  ValidityRX valid;    // #frames by 33: the marker's sensor was valid
};

// Sensor poses → the 33 body markers. tpose_height_m: the performer's T-pose height (> 0).
MagneticMarkers convert_sensors_to_markers(const SensorPoses& poses, const MagneticBlockModel& model,
                                           double tpose_height_m);

// --- The inverse direction, for testing the converter on optical data
// ---------------------------------------

// body_positions: #frames by 3·33 (body-model order). Each block's frame is built from markers: an origin (a
// marker or the mean of some) and two directions between marker groups (Gram–Schmidt, a right-handed third
// axis); the directions are listed in magnetic_block_model.cpp. A frame whose directions degenerate falls
// back on another pair; a frame that cannot be built (coincident markers) is not valid.
SensorPoses derive_sensor_poses(const MatrixRX& body_positions);

// The offsets of each marker in its block's frame, averaged over the valid frames (least squares for rigid
// blocks), in inches, with reference_height_m = tpose_height_m.
MagneticBlockModel measure_block_model(const MatrixRX& body_positions, const SensorPoses& poses,
                                       double tpose_height_m);

// Mean height (z) of the four head markers at a frame: the T-pose height when the frame is the T-pose.
double head_height(const MatrixRX& body_positions, int frame);

}  // namespace keypose
