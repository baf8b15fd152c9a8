// HOSVD (eq. 4.1) and the tensor algebra under it: mode-n flattening, mode-n products, exact reconstruction
// at full rank, the core's all-orthogonality, and the truncated HOSVD against a reference built by hand.
#include "core/style/hosvd.h"

#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "core/style/mode_product.h"
#include "core/style/unfold_tensor.h"
#include "support/test_data.h"

namespace keypose {
namespace {

// A 2 × 3 × 2 tensor with element (i, j, k) = 100·i + 10·j + k (readable in failures).
Tensor3 small_tensor() {
  Tensor3 t(2, 3, 2);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 2; ++k) t(i, j, k) = 100 * i + 10 * j + k;
  return t;
}

// Deterministic pseudo-random values in [-1, 1].
Tensor3 random_tensor(int a, int b, int c, unsigned seed) {
  Tensor3 t(a, b, c);
  unsigned x = seed;
  for (double& v : t.values) {
    x = x * 1664525u + 1013904223u;
    v = static_cast<double>(x >> 8) / (1u << 23) - 1.0;
  }
  return t;
}

// A copy (not a map): the tensors compared are often temporaries.
Eigen::VectorXd as_vector(const Tensor3& t) {
  return Eigen::Map<const Eigen::VectorXd>(t.values.data(), static_cast<Eigen::Index>(t.size()));
}

TEST(UnfoldTensor, ModeTwoColumnsRunFirstModeFastest) {
  const Tensor3 t = small_tensor();
  const Eigen::MatrixXd m = unfold_tensor(t, 1);
  ASSERT_EQ(m.rows(), 3);
  ASSERT_EQ(m.cols(), 4);
  // Row j, column i + 2·k.
  Eigen::MatrixXd expected(3, 4);
  expected << 0, 100, 1, 101,  //
      10, 110, 11, 111,        //
      20, 120, 21, 121;
  EXPECT_EIGEN_NEAR(m, expected, 0.0);
  Eigen::MatrixXd mode3 = unfold_tensor(t, 2);
  Eigen::MatrixXd expected3(2, 6);
  expected3 << 0, 100, 10, 110, 20, 120,  //
      1, 101, 11, 111, 21, 121;
  EXPECT_EIGEN_NEAR(mode3, expected3, 0.0);
}

TEST(UnfoldTensor, FoldInvertsUnfoldInEveryMode) {
  const Tensor3 t = random_tensor(3, 4, 5, 7);
  for (int n = 0; n < 3; ++n) {
    const Tensor3 back = fold_tensor(unfold_tensor(t, n), n, t.dims);
    EXPECT_EIGEN_NEAR(as_vector(back), as_vector(t), 0.0);
  }
}

TEST(ModeProduct, SmallKnownExample) {
  // (T ×2 U)(i, r, k) = Σ_j U(r, j) T(i, j, k) with U = [1 1 1; 0 1 -1].
  const Tensor3 t = small_tensor();
  Eigen::MatrixXd u(2, 3);
  u << 1, 1, 1, 0, 1, -1;
  const Tensor3 p = mode_product(t, u, 1);
  ASSERT_EQ(p.dims[0], 2);
  ASSERT_EQ(p.dims[1], 2);
  ASSERT_EQ(p.dims[2], 2);
  EXPECT_DOUBLE_EQ(p(0, 0, 0), 0 + 10 + 20);
  EXPECT_DOUBLE_EQ(p(1, 0, 1), 101 + 111 + 121);
  EXPECT_DOUBLE_EQ(p(0, 1, 0), 10 - 20);
  EXPECT_DOUBLE_EQ(p(1, 1, 1), 111 - 121);
  // Mode 1: a row of ones sums over i.
  const Tensor3 s = mode_product(t, Eigen::MatrixXd::Ones(1, 2), 0);
  EXPECT_DOUBLE_EQ(s(0, 2, 1), 21 + 121);
}

TEST(ModeProduct, ProductsInDifferentModesCommute) {
  const Tensor3 t = random_tensor(3, 4, 5, 11);
  const Eigen::MatrixXd a = Eigen::MatrixXd::Random(2, 3), c = Eigen::MatrixXd::Random(6, 5);
  const Tensor3 ac = mode_product(mode_product(t, a, 0), c, 2);
  const Tensor3 ca = mode_product(mode_product(t, c, 2), a, 0);
  EXPECT_EIGEN_NEAR(as_vector(ac), as_vector(ca), 1e-12);
  // Same mode twice: (T ×n A) ×n B = T ×n (B·A).
  const Eigen::MatrixXd b = Eigen::MatrixXd::Random(4, 2);
  EXPECT_EIGEN_NEAR(as_vector(mode_product(mode_product(t, a, 0), b, 0)),
                    as_vector(mode_product(t, b * a, 0)), 1e-12);
}

TEST(Hosvd, FullRankReconstructsExactly) {
  const Tensor3 t = random_tensor(12, 5, 4, 3);
  auto h = hosvd(t);
  ASSERT_TRUE(h.ok());
  EXPECT_EQ(h->ranks[0], 12);  // min(12, 5·4)
  EXPECT_EQ(h->ranks[1], 5);
  EXPECT_EQ(h->ranks[2], 4);
  for (int n = 0; n < 3; ++n) {
    const Eigen::MatrixXd& s = h->factors[n];
    EXPECT_EIGEN_NEAR(Eigen::MatrixXd(s.transpose() * s), Eigen::MatrixXd::Identity(s.cols(), s.cols()),
                      1e-12);
  }
  EXPECT_EIGEN_NEAR(as_vector(reconstruct_tensor(*h)), as_vector(t), 1e-12);
}

TEST(Hosvd, CoreIsAllOrthogonalWithOrderedSliceNorms) {
  const Tensor3 t = random_tensor(6, 5, 4, 5);
  auto h = hosvd(t);
  ASSERT_TRUE(h.ok());
  for (int n = 0; n < 3; ++n) {
    // ⟨Q_{i_n = a}, Q_{i_n = b}⟩ = 0 for a ≠ b and ‖Q_{i_n = a}‖ = σ_a of P_(n), decreasing.
    const Eigen::MatrixXd q = unfold_tensor(h->core, n);
    const Eigen::MatrixXd gram = q * q.transpose();
    const Eigen::VectorXd sigma = h->singular_values[n].head(h->ranks[n]);
    EXPECT_EIGEN_NEAR(gram, Eigen::MatrixXd(sigma.array().square().matrix().asDiagonal()), 1e-10);
    for (int a = 1; a < sigma.size(); ++a) EXPECT_GE(sigma[a - 1], sigma[a]);
  }
}

TEST(Hosvd, TruncatedMatchesProjectionOntoLeadingSingularVectors) {
  // Reference by hand: U_n = leading left singular vectors of P_(n) (here from the Gram matrix's
  // eigenvectors), reconstruction P ×1 U1U1ᵀ ×2 U2U2ᵀ ×3 U3U3ᵀ.
  const Tensor3 t = random_tensor(8, 6, 5, 9);
  HosvdOptions o;
  o.ranks = {3, 2, 4};
  auto h = hosvd(t, o);
  ASSERT_TRUE(h.ok());
  Tensor3 reference = t;
  for (int n = 0; n < 3; ++n) {
    const Eigen::MatrixXd unfolded = unfold_tensor(t, n);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(unfolded * unfolded.transpose());
    const Eigen::MatrixXd u = eig.eigenvectors().rightCols(o.ranks[n]);  // eigenvalues ascend
    reference = mode_product(reference, u * u.transpose(), n);
    EXPECT_EQ(h->factors[n].cols(), o.ranks[n]);
  }
  EXPECT_EIGEN_NEAR(as_vector(reconstruct_tensor(*h)), as_vector(reference), 1e-10);
  // Truncation loses something on a random tensor.
  EXPECT_GT((as_vector(reconstruct_tensor(*h)) - as_vector(t)).norm(), 0.1);
}

TEST(Hosvd, LowMultilinearRankTensorIsExactAtThatRank) {
  // P = G ×1 A ×2 B ×3 C with a 2 × 2 × 2 core: the truncated HOSVD at ranks (2, 2, 2) is exact.
  const Tensor3 g = random_tensor(2, 2, 2, 1);
  const Tensor3 p = mode_product(
      mode_product(mode_product(g, Eigen::MatrixXd::Random(7, 2), 0), Eigen::MatrixXd::Random(5, 2), 1),
      Eigen::MatrixXd::Random(4, 2), 2);
  HosvdOptions o;
  o.ranks = {2, 2, 2};
  auto h = hosvd(p, o);
  ASSERT_TRUE(h.ok());
  EXPECT_EIGEN_NEAR(as_vector(reconstruct_tensor(*h)), as_vector(p), 1e-10);
  EXPECT_NEAR(h->singular_values[0][2], 0.0, 1e-10);
}

TEST(Hosvd, RejectsBadInput) {
  EXPECT_EQ(hosvd(Tensor3()).error().code, ErrorCode::kEmptyInput);
  HosvdOptions o;
  o.ranks = {1, -1, 1};
  auto bad = hosvd(random_tensor(2, 2, 2, 1), o);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code, ErrorCode::kInvalidArgument);
  EXPECT_NE(bad.error().message.find("mode 2"), std::string::npos) << bad.error().message;
  Tensor3 nan = random_tensor(2, 2, 2, 1);
  nan(1, 1, 1) = std::nan("");
  EXPECT_EQ(hosvd(nan).error().code, ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace keypose
