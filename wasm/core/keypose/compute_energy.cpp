#include "core/keypose/compute_energy.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/body/body_frame.h"
#include "core/body/body_model.h"
#include "core/signal/gaussian_smooth.h"

namespace keypose {

namespace {

// Frames are rows of contiguous coordinates (row-major). row(k) returns frame k's 3·#markers coordinates
// (the body motion's floats, or body-frame doubles); the differences are taken in double. Raw loops and no
// whole-take temporaries keep 3 minutes of 120 fps motion within milliseconds.
template <typename RowFn>
std::vector<double> energy_of(Eigen::Index n, Eigen::Index markers, double fps, const Eigen::VectorXd& w,
                              EnergyFormula formula, RowFn row) {
  std::vector<double> e(static_cast<size_t>(n));
  for (Eigen::Index t = 0; t < n; ++t) {
    const Eigen::Index before = t > 0 ? t - 1 : 0;
    const Eigen::Index after = t + 1 < n ? t + 1 : n - 1;
    const double rate = fps / static_cast<double>(after - before);
    const auto* b = row(after);
    const auto* a = row(before);
    auto d = [&](Eigen::Index c) { return (static_cast<double>(b[c]) - static_cast<double>(a[c])) * rate; };
    double sx = 0, sy = 0, sz = 0, total = 0;
    for (Eigen::Index m = 0; m < markers; ++m) {
      const double vx = d(3 * m), vy = d(3 * m + 1), vz = d(3 * m + 2);
      if (formula == EnergyFormula::kNormOfSum) {
        sx += w[m] * vx;
        sy += w[m] * vy;
        sz += w[m] * vz;
      } else {
        total += w[m] * std::sqrt(vx * vx + vy * vy + vz * vz);
      }
    }
    e[static_cast<size_t>(t)] =
        formula == EnergyFormula::kNormOfSum ? std::sqrt(sx * sx + sy * sy + sz * sz) : total;
  }
  return e;
}

// Frame k's positions in its body-centred system (as to_body_frame): q = Rᵀ (p − origin). Keeps the last
// three transformed frames, which is all the central differences need.
class BodyFrameRows {
 public:
  BodyFrameRows(const MatrixRXf& p, const BodyFrames& frames) : p_(p), frames_(frames), ring_(3, p.cols()) {}

  const double* operator()(Eigen::Index k) {
    double* q = ring_.data() + (k % 3) * p_.cols();
    if (held_[k % 3] == k) return q;
    held_[k % 3] = k;
    const double* r = frames_.rotation.data() + 9 * k;  // row-major 3x3, columns are the body axes
    const double* o = frames_.origin.data() + 3 * k;
    const float* in = p_.data() + k * p_.cols();
    for (Eigen::Index m = 0; m < p_.cols() / 3; ++m) {
      const double dx = in[3 * m] - o[0], dy = in[3 * m + 1] - o[1], dz = in[3 * m + 2] - o[2];
      for (int j = 0; j < 3; ++j) q[3 * m + j] = r[j] * dx + r[3 + j] * dy + r[6 + j] * dz;
    }
    return q;
  }

 private:
  const MatrixRXf& p_;
  const BodyFrames& frames_;
  MatrixRX ring_;
  Eigen::Index held_[3] = {-1, -1, -1};
};

std::vector<double> smoothed(std::vector<double> e, double sigma_frames) {
  if (sigma_frames <= 0) return e;
  const MatrixRX column = Eigen::Map<const MatrixRX>(e.data(), static_cast<Eigen::Index>(e.size()), 1);
  const MatrixRX s = gaussian_smooth(column, sigma_frames);
  for (size_t t = 0; t < e.size(); ++t) e[t] = s(static_cast<Eigen::Index>(t), 0);
  return e;
}

}  // namespace

Result<EnergyCurves> compute_energy(const BodyMotion& motion, const EnergyOptions& options) {
  const MatrixRXf& p = motion.positions;
  if (p.cols() != 3 * kBodyMarkerCount)
    return make_error(
        ErrorCode::kInvalidArgument,
        "compute_energy: positions have " + std::to_string(p.cols()) + " columns, expected 3·33 = 99");
  if (p.rows() < 2)
    return make_error(ErrorCode::kEmptyInput,
                      "compute_energy: " + std::to_string(p.rows()) + " frames, need at least 2");
  if (!(motion.fps > 0) || !std::isfinite(motion.fps))
    return make_error(ErrorCode::kInvalidArgument, "compute_energy: the motion has no valid frame rate");
  if (!std::all_of(p.data(), p.data() + p.size(), [](float v) { return std::isfinite(v); }))
    return make_error(ErrorCode::kInvalidArgument, "compute_energy: positions contain NaN or infinity");

  if (!(options.smooth_sigma_s >= 0) || !std::isfinite(options.smooth_sigma_s))
    return make_error(ErrorCode::kInvalidArgument, "compute_energy: smooth_sigma_s must be >= 0 seconds");

  Eigen::VectorXd w = Eigen::VectorXd::Ones(kBodyMarkerCount);
  if (options.weights == EnergyWeights::kMass) {
    const BodyModel& model = body_model();
    for (int m = 0; m < kBodyMarkerCount; ++m) w[m] = model.markers[static_cast<size_t>(m)].mass_weight;
  }
  EnergyCurves out;
  out.fps = motion.fps;
  const double sigma = options.smooth_sigma_s * motion.fps;
  const Eigen::Index n = p.rows(), markers = kBodyMarkerCount;
  out.global = smoothed(energy_of(n, markers, motion.fps, w, options.formula,
                                  [&](Eigen::Index k) { return p.data() + k * p.cols(); }),
                        sigma);
  const BodyFrames frames = body_frames(p);
  out.local =
      smoothed(energy_of(n, markers, motion.fps, w, options.formula, BodyFrameRows(p, frames)), sigma);
  return out;
}

}  // namespace keypose
