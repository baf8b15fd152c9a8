#include "core/style/translate_style.h"

#include <cmath>

#include <Eigen/Cholesky>

#include "core/body/body_model.h"
#include "core/style/cut_task_cell.h"
#include "core/style/rebuild_style_segment.h"

namespace keypose {

Result<MatrixRX> translate_style(const TaskModel& model, const MatrixRX& posture, const std::string& from,
                                 const std::string& to) {
  const int a = model.person_index(from), b = model.person_index(to);
  if (a < 0) return make_error(ErrorCode::kInvalidArgument, "translate_style: no person '" + from + "'");
  if (b < 0) return make_error(ErrorCode::kInvalidArgument, "translate_style: no person '" + to + "'");
  if (posture.rows() < 2 || posture.cols() != 3 * kBodyMarkerCount || !posture.allFinite())
    return make_error(ErrorCode::kInvalidArgument,
                      "translate_style: the segment must be at least 2 frames by 99 finite values");
  const TensorCompletion& c = model.completion;
  const Eigen::VectorXd d = task_cell_vector(posture, model.frames_per_segment);
  const Eigen::VectorXd p = c.people.row(a).transpose();
  const int stride = static_cast<int>(c.people.cols()), width = static_cast<int>(c.tasks.cols());
  // d ≈ M t̃ with column b of M the core's block b contracted with A's factor.
  Eigen::MatrixXd m(c.core.rows(), width);
  for (int col = 0; col < width; ++col) m.col(col) = c.core.middleCols(stride * col, stride) * p;
  Eigen::VectorXd t = Eigen::VectorXd::Ones(width);
  if (width > 1) {
    const auto design = m.rightCols(width - 1);
    const Eigen::MatrixXd gram =
        design.transpose() * design + c.lambda * Eigen::MatrixXd::Identity(width - 1, width - 1);
    t.tail(width - 1) = gram.ldlt().solve(design.transpose() * (d - c.offsets.col(a) - m.col(0)));
  }
  const int frames =
      std::max(2, static_cast<int>(std::lround(posture.rows() * model.tempo[b] / model.tempo[a])));
  auto out = rebuild_style_segment(c.synthesize(b, t), frames);
  if (!out) return make_error(out.error().code, "translate_style: " + out.error().message);
  return out;
}

}  // namespace keypose
