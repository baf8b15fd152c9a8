// Completion of an incomplete position × people × task tensor (issue 25): not every person dances every task,
// so the cells that exist are fitted by a multilinear model and the missing ones are read off it.
//
// The model is the tensor model of eq. 4.1, P = Q ×1 S_1 ×2 S_2 ×3 S_3, with the position factor and the core
// merged into G = Q ×1 S_1 (Vasilescu and Terzopoulos' "TensorFaces" form, D = Z ×2 U_people ×3 U_tasks),
// and a free offset per person:
//
//   d_jk ≈ o_j + G (t̃_k ⊗ p̃_j),   p̃_j = [1; p_j] ∈ R^(1+R_p),   t̃_k = [1; t_k] ∈ R^(1+R_t),
//
// where d_jk is the style vector of person j's task k and G is #positions by (1+R_p)(1+R_t). The leading 1s
// give the model a mean and a shape per task (G's columns with p̃[0] = 1); o_j is the person's posture offset,
// free for every person as in the additive "task mean plus person offset" (the columns that would pair p_j
// with the task constant are left out: o_j holds them), so the additive model is the case R_p = 0 and the
// R_p·R_t interaction columns are what the rank buys: a person changing a task's shape differently per task
// (a larger amplitude, a deeper bend). A rank-R_p person subspace alone (no o_j) was measured first and lost
// to the additive baseline on most demo cells (best on 31 of 64): eight people's offsets do not fit in two
// dimensions.
//
// Why alternating least squares over the observed cells (and not the HOSVD of a filled tensor): the HOSVD's
// S_n are the singular vectors of unfoldings in which every cell must be present, and any filling (zeros, the
// mean) enters the factors as if it were data. ALS minimises the error on the cells that exist only,
//
//   Σ_{(j,k) observed} ‖d_jk − o_j − G (t̃_k ⊗ p̃_j)‖² + λ (‖G_interaction‖² + Σ_j ‖p_j‖²)
//                                                  + 10⁻³ λ (‖G_task shapes‖² + Σ_k ‖t_k‖²) + κ Σ_j ‖o_j‖²,
//
// each step a ridge least-squares problem with the others fixed (every o_j; every p_j; every t_k; G), so the
// loss never rises (Tomasi and Bro 2005, "PARAFAC and missing values"; Acar et al. 2011 for CP; here the
// Tucker form). The ridge λ = ridge · (mean squared distance of the observed cells from their mean) keeps a
// factor seen in few cells from fitting noise and fixes the scale that G and the factors would otherwise
// trade; the task shapes, which all of a task's cells pin down, take only 10⁻³ of it (a full ridge pulled
// them towards the grand mean: 37 mm instead of 27 at ridge 0.3, measured); κ = ridge (in cells) does the
// same for the offsets against the grand mean. 25 sweeps by default (an early stop: 26.6 mm against 26.8 mm
// after 200, at a fifth of the time).
//
// Stated rank: R_p = person_rank (default 1, ridge 0.1: on the demo's leave-one-cell-out, 200 sweeps, rank 1
// gave 26.6-27.4 mm over ridges 0.03-0.3 and rank 2 27.7-29.1 mm; the performers differ mainly in one
// amplitude; measured in tests/accuracy/test_synthesize_task_on_demo.cpp) and R_t = #tasks − 1 (full: each
// task keeps its own shape, seen in all the dancers who have it). Both are capped at the mode's size − 1. The
// data lie in the span of the observed cells (at most #observed dimensions), so the fit runs in an
// orthonormal basis of that span (thin QR) and G is mapped back: the same optimum, 2376-long vectors never
// touched in the loop. Initialised deterministically from the additive fill (task mean plus person offset)
// and the leading singular vectors of its people and task unfoldings.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/result.h"
#include "core/style/style_types.h"

namespace keypose {

struct TensorCompletionOptions {
  int person_rank = 1;  // R_p (capped at #people − 1)
  int task_rank = 0;    // R_t; 0: #tasks − 1 (full); capped at #tasks − 1
  double ridge = 0.1;   // λ as a share of the observed cells' mean squared spread
  int max_iterations =
      25;  // measured on the demo: 25 sweeps 26.6 mm, 200 sweeps 26.8 mm, at a fifth of the time
  double tolerance = 1e-6;  // or stop sooner when the loss falls by less than this share in one sweep
};

struct TensorCompletion {
  Eigen::MatrixXd core;     // G: #positions by (1+R_p)(1+R_t), column a + (1+R_p)·b pairs p̃[a] with t̃[b]
  Eigen::MatrixXd offsets;  // o: #positions by #people
  Eigen::MatrixXd people;   // #people by 1+R_p: row j is p̃_jᵀ (first column 1)
  Eigen::MatrixXd tasks;    // #tasks by 1+R_t: row k is t̃_kᵀ (first column 1)
  Tensor3 completed;        // the observed cells as given, the missing ones G (t̃_k ⊗ p̃_j)
  int filled = 0;           // cells that were missing
  int iterations = 0;
  double lambda = 0;        // the ridge λ as used (metres² per cell)
  double observed_rms = 0;  // root mean squared residual per value over the observed cells (metres)

  // o_j + G (t̃ ⊗ p̃_j) for person j and any task factor row t̃ (a model task's, or one estimated).
  Eigen::VectorXd synthesize(int person, const Eigen::VectorXd& task) const;
  Eigen::VectorXd cell(int person, int task) const { return synthesize(person, tasks.row(task).transpose()); }
};

// data: #positions by #people by #tasks (the style vectors as columns); observed: #people·#tasks flags,
// cell (j, k) at j + #people·k (the tensor's own column order); unobserved values are ignored.
// kEmptyInput for an empty tensor; kInvalidArgument for a flag count that does not match, a negative rank,
// a ridge that is not positive, fewer than one iteration, or non-finite observed values; kNotEnoughData when
// a person or a task has no observed cell (the message gives its index).
Result<TensorCompletion> complete_tensor(const Tensor3& data, const std::vector<bool>& observed,
                                         const TensorCompletionOptions& options = {});

}  // namespace keypose
