// The core works Z up; files come X, Y or Z up (and C3D's POINT:Y_SCREEN can say -X, -Y or -Z). This is the
// one rotation every reader turns a file's axes with, and its transpose the one writers turn back with.
#pragma once

#include <Eigen/Core>

namespace keypose {

// The proper rotation (det +1, so left and right are kept) taking the file's up axis to +Z, keeping X where
// it can: p_core = R · p_file with
//   +Y: +90° about X, (x, y, z) → (x, −z, y)     −Y: −90° about X, (x, y, z) → (x, z, −y)
//   +X: −90° about Y, (x, y, z) → (−z, y, x)     −X: +90° about Y, (x, y, z) → (z, y, −x)
//   +Z: identity                                 −Z: 180° about X, (x, y, z) → (x, −y, −z)
// up: 'x', 'y' or 'z' (upper case too); anything else is taken as 'z'. negative: the file's up is −up.
Eigen::Matrix3d rotation_to_z_up(char up, bool negative = false);

}  // namespace keypose
