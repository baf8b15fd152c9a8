#include "core/body/fit_upright_and_scale.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "core/body/body_model.h"
#include "core/signal/median.h"

namespace keypose {

namespace {

using Vec = Eigen::Vector3d;

constexpr double kRestHeight = 1.75;
constexpr double kTypicalHeight = 1.7;
constexpr double kMinHeight = 1.0, kMaxHeight = 2.2;

double unit_metres(const std::string& unit) {
  if (unit == "cm") return 0.01;
  if (unit == "mm") return 0.001;
  if (unit == "dm") return 0.1;
  if (unit == "in") return 0.0254;
  if (unit == "in/0.45") return 0.0254 / 0.45;
  return 1;
}

std::string metres_text(double m) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f m", m);
  return text;
}

}  // namespace

void fit_upright_and_scale(BodyMotion& motion, const std::string& source_unit, bool unit_stated,
                           double scale_override) {
  const BodyModel& model = body_model();
  const Eigen::Index frames = motion.positions.rows();
  if (frames == 0 || motion.positions.cols() != 3 * kBodyMarkerCount) return;
  const Eigen::Index step = std::max<Eigen::Index>(1, frames / 500);
  auto at = [&](Eigen::Index t, const char* name) -> Vec {
    return motion.positions.block<1, 3>(t, 3 * model.index_of(name)).transpose().cast<double>();
  };
  auto waist = [&](Eigen::Index t) {
    return Vec(0.25 * (at(t, "LFWT") + at(t, "RFWT") + at(t, "LBWT") + at(t, "RBWT")));
  };
  auto found = [&](const char* name) {
    return motion.found.size() == 0 || motion.found(0, model.index_of(name));
  };

  // Upright.
  std::vector<double> ux, uy, uz;
  for (Eigen::Index t = 0; t < frames; t += step) {
    const Vec u = 0.5 * (at(t, "C7") + at(t, "CLAV")) - waist(t);
    if (!u.allFinite()) continue;
    ux.push_back(u.x()), uy.push_back(u.y()), uz.push_back(u.z());
  }
  const Vec up(median(ux), median(uy), median(uz));
  if (up.norm() > 0) {
    Eigen::Index axis = 0;
    up.cwiseAbs().maxCoeff(&axis);
    Vec snapped = Vec::Zero();
    snapped[axis] = up[axis] > 0 ? 1 : -1;
    if (snapped != Vec::UnitZ()) {
      Eigen::Matrix3d turn = Eigen::Quaterniond::FromTwoVectors(snapped, Vec::UnitZ()).toRotationMatrix();
      if (snapped == -Vec::UnitZ()) turn = Eigen::AngleAxisd(EIGEN_PI, Vec::UnitX()).toRotationMatrix();
      for (Eigen::Index t = 0; t < frames; ++t)
        for (int m = 0; m < kBodyMarkerCount; ++m)
          motion.positions.block<1, 3>(t, 3 * m) =
              (turn * motion.positions.block<1, 3>(t, 3 * m).transpose().cast<double>())
                  .transpose()
                  .cast<float>();
      motion.mapping.turned_upright = true;
      const char* names[] = {"X", "Y", "Z"};
      motion.warnings.push_back(std::string("the body's up direction is the file's ") +
                                (up[axis] > 0 ? "+" : "−") + names[axis] +
                                ": turned upright (head above the feet)");
    }
  }

  // Size from the segments the file holds.
  const std::vector<std::pair<const char*, const char*>> segments = {
      {"LANK", "LKNE"}, {"RANK", "RKNE"}, {"LKNE", "LFWT"}, {"RKNE", "RFWT"}, {"C7", nullptr}};
  auto rest_of = [&](const char* name) { return model.markers[model.index_of(name)].rest; };
  const Vec rest_waist = model.rest_center();
  double rest_sum = 0;
  std::vector<std::pair<const char*, const char*>> used;
  for (const auto& [a, b] : segments) {
    if (!found(a) || (b && !found(b)) ||
        (!b && !(found("LFWT") && found("RFWT") && found("LBWT") && found("RBWT"))))
      continue;
    used.push_back({a, b});
    rest_sum += ((b ? rest_of(b) : rest_waist) - rest_of(a)).norm();
  }
  double height = 0;
  if (rest_sum > 0) {
    std::vector<double> ratios;
    for (Eigen::Index t = 0; t < frames; t += step) {
      double sum = 0;
      for (const auto& [a, b] : used) sum += ((b ? at(t, b) : waist(t)) - at(t, a)).norm();
      if (std::isfinite(sum) && sum > 0) ratios.push_back(sum / rest_sum);
    }
    height = median(ratios) * kRestHeight;
  }
  double scale = 1;
  std::string basis = "the file's unit (" + source_unit + ")";
  if (scale_override > 0) {
    scale = scale_override;
    basis = "the scale given with the mapping";
  } else if (height > 0 && (height < kMinHeight || height > kMaxHeight)) {
    if (unit_stated) {
      motion.warnings.push_back("the body is " + metres_text(height) + " tall in the file's stated unit (" +
                                source_unit + "); kept as the file says");
    } else {
      const double from = unit_metres(source_unit);
      double best_miss = 1e300;
      std::string best_unit;
      for (const char* unit : {"m", "dm", "cm", "mm", "in", "in/0.45"}) {
        const double f = unit_metres(unit) / from;
        const double miss = std::abs(std::log(height * f / kTypicalHeight));
        if (miss < best_miss) best_miss = miss, scale = f, best_unit = unit;
      }
      const double fitted = height * scale;
      if (fitted < kMinHeight || fitted > kMaxHeight) {
        scale = kTypicalHeight / height;
        basis = "the rig's proportions (no length unit fits: scaled to 1.70 m)";
      } else {
        basis = "the rig's proportions (leg and trunk lengths): unit read as " + best_unit + ", not " +
                source_unit;
      }
    }
  }
  if (scale != 1) {
    motion.positions = (motion.positions.cast<double>() * scale).cast<float>();  // per sample, no copy
    motion.warnings.push_back("size from " + basis + ": " + metres_text(height) + " became " +
                              metres_text(height * scale) + " tall");
  }
  motion.mapping.scale = scale;
  motion.mapping.scale_basis = basis;
  motion.mapping.height_m = height * scale;
}

}  // namespace keypose
