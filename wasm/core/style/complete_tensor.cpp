#include "core/style/complete_tensor.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <Eigen/SVD>

namespace keypose {
namespace {

constexpr const char* kName = "complete_tensor: ";
constexpr double kTaskShapeShare = 1e-3;

struct Cell {
  int person, task;
};

// t̃ ⊗ p̃ with the index a + (1+R_p)·b of the core's columns.
Eigen::VectorXd pair_of(const Eigen::VectorXd& p, const Eigen::VectorXd& t) {
  Eigen::VectorXd x(p.size() * t.size());
  for (Eigen::Index b = 0; b < t.size(); ++b) x.segment(b * p.size(), p.size()) = t[b] * p;
  return x;
}

// The leading `rank` left singular vectors of `unfolded`, scaled to unit root mean square per entry.
Eigen::MatrixXd leading_directions(const Eigen::MatrixXd& unfolded, int rank) {
  if (rank == 0) return Eigen::MatrixXd(unfolded.rows(), 0);
  Eigen::BDCSVD<Eigen::MatrixXd> svd(unfolded, Eigen::ComputeThinU);
  Eigen::MatrixXd u = svd.matrixU().leftCols(rank) * std::sqrt(static_cast<double>(unfolded.rows()));
  for (int c = 0; c < rank; ++c) {  // the sign fixed, as in hosvd: a deterministic start
    Eigen::Index largest = 0;
    u.col(c).cwiseAbs().maxCoeff(&largest);
    if (u(largest, c) < 0) u.col(c) *= -1;
  }
  return u;
}

// The ALS state in the reduced coordinates: y[c] are the observed cells in the QR basis.
struct Fit {
  const std::vector<Cell>& cells;
  const std::vector<Eigen::VectorXd>& y;
  double lambda;
  double offset_ridge;               // κ: o_j = Σ residuals / (#cells of j + κ)
  Eigen::MatrixXd g, people, tasks;  // g: r by a·b; the columns (a ≥ 1, b = 0) stay zero (o_j has them)
  Eigen::MatrixXd offsets;           // r by #people

  int a() const { return static_cast<int>(people.cols()); }
  int b() const { return static_cast<int>(tasks.cols()); }

  Eigen::VectorXd x(size_t c) const {
    return pair_of(people.row(cells[c].person).transpose(), tasks.row(cells[c].task).transpose());
  }

  Eigen::VectorXd target(size_t c) const { return y[c] - offsets.col(cells[c].person); }

  // The ridge on G's column: the interaction (a ≥ 1) takes λ; the task shapes (a = 0), which every task's
  // cells pin down, only kTaskShapeShare of it (enough to fix the scale they trade with t_k); the grand mean
  // none.
  double column_ridge(int col) const {
    if (col == 0) return 0;
    return col % a() == 0 ? kTaskShapeShare * lambda : lambda;
  }

  double loss() const {
    double sum = 0;
    for (size_t c = 0; c < cells.size(); ++c) sum += (target(c) - g * x(c)).squaredNorm();
    for (int col = 0; col < g.cols(); ++col) sum += column_ridge(col) * g.col(col).squaredNorm();
    return sum + offset_ridge * offsets.squaredNorm() + lambda * people.rightCols(a() - 1).squaredNorm() +
           kTaskShapeShare * lambda * tasks.rightCols(b() - 1).squaredNorm();
  }

  void update_offsets() {
    offsets.setZero();
    std::vector<double> count(offsets.cols(), offset_ridge);
    for (size_t c = 0; c < cells.size(); ++c) {
      offsets.col(cells[c].person) += y[c] - g * x(c);
      count[cells[c].person] += 1;
    }
    for (Eigen::Index j = 0; j < offsets.cols(); ++j) offsets.col(j) /= count[j];
  }

  // The core's free columns: all but the person directions paired with the task constant (a ≥ 1, b = 0).
  std::vector<int> free_columns() const {
    std::vector<int> out;
    for (int col = 0; col < a() * b(); ++col)
      if (col == 0 || col >= a()) out.push_back(col);
    return out;
  }

  void update_core() {
    const std::vector<int> columns = free_columns();
    const int width = static_cast<int>(columns.size());
    Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(width, width);
    for (int i = 0; i < width; ++i) gram(i, i) = column_ridge(columns[i]);
    Eigen::MatrixXd cross = Eigen::MatrixXd::Zero(g.rows(), width);
    Eigen::VectorXd xc(width);
    for (size_t c = 0; c < cells.size(); ++c) {
      const Eigen::VectorXd full = x(c);
      for (int i = 0; i < width; ++i) xc[i] = full[columns[i]];
      gram.noalias() += xc * xc.transpose();
      cross.noalias() += target(c) * xc.transpose();
    }
    const Eigen::MatrixXd solved = gram.ldlt().solve(cross.transpose()).transpose();
    g.setZero();
    for (int i = 0; i < width; ++i) g.col(columns[i]) = solved.col(i);
  }

  // The rows of one mode (people: the p̃ factor, tasks: the t̃ factor) with the other fixed: each cell gives
  // y ≈ M [1; f] with M the core contracted with the other factor.
  void update_mode(bool people_mode) {
    Eigen::MatrixXd& own = people_mode ? people : tasks;
    const Eigen::MatrixXd& other = people_mode ? tasks : people;
    const int size = static_cast<int>(own.cols()) - 1;
    if (size == 0) return;
    const int stride = a();
    const double ridge = people_mode ? lambda : kTaskShapeShare * lambda;
    std::vector<Eigen::MatrixXd> grams(own.rows(), ridge * Eigen::MatrixXd::Identity(size, size));
    std::vector<Eigen::VectorXd> rhs(own.rows(), Eigen::VectorXd::Zero(size));
    Eigen::MatrixXd m(g.rows(), own.cols());
    for (size_t c = 0; c < cells.size(); ++c) {
      const int mine = people_mode ? cells[c].person : cells[c].task;
      const Eigen::VectorXd f = other.row(people_mode ? cells[c].task : cells[c].person).transpose();
      m.setZero();
      if (people_mode)  // column a of M: Σ_b t̃[b] G[:, a + stride·b]
        for (int bi = 0; bi < b(); ++bi) m += f[bi] * g.middleCols(stride * bi, stride);
      else  // column b of M: Σ_a p̃[a] G[:, a + stride·b]
        for (int bi = 0; bi < b(); ++bi) m.col(bi) = g.middleCols(stride * bi, stride) * f;
      const auto design = m.rightCols(size);
      grams[mine].noalias() += design.transpose() * design;
      rhs[mine].noalias() += design.transpose() * (target(c) - m.col(0));
    }
    for (Eigen::Index r = 0; r < own.rows(); ++r) own.row(r).tail(size) = grams[r].ldlt().solve(rhs[r]);
  }
};

}  // namespace

Eigen::VectorXd TensorCompletion::synthesize(int person, const Eigen::VectorXd& task) const {
  return offsets.col(person) + core * pair_of(people.row(person).transpose(), task);
}

Result<TensorCompletion> complete_tensor(const Tensor3& data, const std::vector<bool>& observed,
                                         const TensorCompletionOptions& options) {
  const int n = data.dims[0], people = data.dims[1], tasks = data.dims[2];
  if (data.size() == 0) return make_error(ErrorCode::kEmptyInput, std::string(kName) + "the tensor is empty");
  if (observed.size() != static_cast<size_t>(people) * tasks)
    return make_error(ErrorCode::kInvalidArgument, kName + std::to_string(observed.size()) +
                                                       " observed flags for " + std::to_string(people) +
                                                       " people by " + std::to_string(tasks) + " tasks");
  if (options.person_rank < 0 || options.task_rank < 0)
    return make_error(ErrorCode::kInvalidArgument, std::string(kName) + "a rank is negative");
  if (!(options.ridge > 0) || options.max_iterations < 1)
    return make_error(ErrorCode::kInvalidArgument,
                      std::string(kName) + "the ridge must be positive and the iterations at least one");
  std::vector<Cell> cells;
  std::vector<int> per_person(people, 0), per_task(tasks, 0);
  for (int k = 0; k < tasks; ++k)
    for (int j = 0; j < people; ++j)
      if (observed[j + static_cast<size_t>(people) * k]) {
        cells.push_back({j, k});
        ++per_person[j];
        ++per_task[k];
      }
  for (int j = 0; j < people; ++j)
    if (!per_person[j])
      return make_error(ErrorCode::kNotEnoughData,
                        kName + std::string("person ") + std::to_string(j) + " has no observed cell");
  for (int k = 0; k < tasks; ++k)
    if (!per_task[k])
      return make_error(ErrorCode::kNotEnoughData,
                        kName + std::string("task ") + std::to_string(k) + " has no observed cell");
  const int count = static_cast<int>(cells.size());
  Eigen::MatrixXd d(n, count);
  for (int c = 0; c < count; ++c)
    for (int i = 0; i < n; ++i) d(i, c) = data(i, cells[c].person, cells[c].task);
  if (!d.allFinite())
    return make_error(ErrorCode::kInvalidArgument,
                      std::string(kName) + "an observed cell has non-finite values");

  // The observed cells' span: an orthonormal basis q (n by r) and their coordinates in it.
  const int r = std::min(n, count);
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(d);
  const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(n, r);
  const Eigen::MatrixXd coordinates = q.transpose() * d;
  std::vector<Eigen::VectorXd> y(count);
  for (int c = 0; c < count; ++c) y[c] = coordinates.col(c);
  const Eigen::VectorXd mean = coordinates.rowwise().mean();
  const double spread = (coordinates.colwise() - mean).colwise().squaredNorm().mean();

  // The additive fill: task mean plus the person's mean offset from the task means.
  std::vector<Eigen::VectorXd> task_mean(tasks, Eigen::VectorXd::Zero(r));
  std::vector<Eigen::VectorXd> offset(people, Eigen::VectorXd::Zero(r));
  for (int c = 0; c < count; ++c) task_mean[cells[c].task] += y[c] / per_task[cells[c].task];
  for (int c = 0; c < count; ++c)
    offset[cells[c].person] += (y[c] - task_mean[cells[c].task]) / per_person[cells[c].person];
  Eigen::MatrixXd people_unfolded(people, static_cast<Eigen::Index>(r) * tasks);
  Eigen::MatrixXd tasks_unfolded(tasks, static_cast<Eigen::Index>(r) * people);
  std::vector<char> seen(static_cast<size_t>(people) * tasks, 0);
  for (int c = 0; c < count; ++c) seen[cells[c].person + static_cast<size_t>(people) * cells[c].task] = 1;
  {
    int c = 0;
    for (int k = 0; k < tasks; ++k)
      for (int j = 0; j < people; ++j) {
        const bool here = seen[j + static_cast<size_t>(people) * k];
        // The tasks' start from the cells about their mean, the people's from what the additive fill leaves
        // (the interaction the person factor is for).
        const Eigen::VectorXd v = here ? y[c] : Eigen::VectorXd(task_mean[k] + offset[j]);
        c += here;
        tasks_unfolded.row(k).segment(static_cast<Eigen::Index>(r) * j, r) = (v - mean).transpose();
        people_unfolded.row(j).segment(static_cast<Eigen::Index>(r) * k, r) =
            (v - task_mean[k] - offset[j]).transpose();
      }
  }
  const int rank_p = std::min(options.person_rank, people - 1);
  const int rank_t = options.task_rank == 0 ? tasks - 1 : std::min(options.task_rank, tasks - 1);
  Fit fit{cells,
          y,
          options.ridge * std::max(spread, 1e-12),
          options.ridge,
          Eigen::MatrixXd(),
          Eigen::MatrixXd::Ones(people, 1 + rank_p),
          Eigen::MatrixXd::Ones(tasks, 1 + rank_t),
          Eigen::MatrixXd::Zero(r, people)};
  fit.people.rightCols(rank_p) = leading_directions(people_unfolded, rank_p);
  fit.tasks.rightCols(rank_t) = leading_directions(tasks_unfolded, rank_t);
  fit.g = Eigen::MatrixXd::Zero(r, (1 + rank_p) * (1 + rank_t));

  for (int j = 0; j < people; ++j) fit.offsets.col(j) = offset[j];

  TensorCompletion out;
  fit.update_core();
  double loss = fit.loss();
  for (out.iterations = 1; out.iterations <= options.max_iterations; ++out.iterations) {
    fit.update_offsets();
    fit.update_mode(true);
    fit.update_mode(false);
    fit.update_core();
    const double next = fit.loss();
    const bool settled = loss - next <= options.tolerance * loss;
    loss = next;
    if (settled) break;
  }
  out.iterations = std::min(out.iterations, options.max_iterations);
  double residual = 0;
  for (int c = 0; c < count; ++c) residual += (fit.target(c) - fit.g * fit.x(c)).squaredNorm();
  out.observed_rms = std::sqrt(residual / (static_cast<double>(count) * n));
  out.core = q * fit.g;
  out.offsets = q * fit.offsets;
  out.lambda = fit.lambda;
  out.people = std::move(fit.people);
  out.tasks = std::move(fit.tasks);
  out.completed = data;
  for (int k = 0; k < tasks; ++k)
    for (int j = 0; j < people; ++j) {
      if (seen[j + static_cast<size_t>(people) * k]) continue;
      ++out.filled;
      const Eigen::VectorXd v = out.cell(j, k);
      for (int i = 0; i < n; ++i) out.completed(i, j, k) = v[i];
    }
  return out;
}

}  // namespace keypose
