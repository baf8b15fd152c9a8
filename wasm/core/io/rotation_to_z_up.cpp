#include "core/io/rotation_to_z_up.h"

#include <cctype>

namespace keypose {

Eigen::Matrix3d rotation_to_z_up(char up, bool negative) {
  const double s = negative ? -1.0 : 1.0;
  Eigen::Matrix3d r;
  switch (std::tolower(static_cast<unsigned char>(up))) {
    case 'y':  // the file's up (s·Y) becomes +Z, its forward Z becomes −s·Y
      r << 1, 0, 0, 0, 0, -s, 0, s, 0;
      break;
    case 'x':  // the file's up (s·X) becomes +Z, its Z becomes −s·X
      r << 0, 0, -s, 0, 1, 0, s, 0, 0;
      break;
    default:  // Z up: unchanged, or turned over about X
      r << 1, 0, 0, 0, s, 0, 0, 0, s;
  }
  return r;
}

}  // namespace keypose
