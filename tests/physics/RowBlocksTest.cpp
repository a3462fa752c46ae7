// RowBlocks: a joint's rows solved as one block. Its small inverse against Eigen's, and
// which rows it groups.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "physics/solvers/RowBlocks.h"

namespace tether {
namespace {

// K^-1 by the adjugate (2 x 2, 3 x 3) or LDL^T (4 to 6) agrees with Eigen's dense inverse
// on random symmetric positive definite matrices, with and without coupling.
TEST(RowBlocks, InverseMatchesADenseInverse) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int n = 2; n <= RowBlocks<3>::maxRows; ++n) {
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::MatrixXd A(n, n);
      for (int k = 0; k < n * n; ++k) A.data()[k] = uniform(random);
      const Eigen::MatrixXd K = A * A.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rowMajor = K, inverse(n, n);
      ASSERT_TRUE(RowBlocks<3>::invert(rowMajor.data(), n, inverse.data())) << n;
      const Eigen::MatrixXd expected = K.inverse();
      EXPECT_LT((inverse - expected).norm(), 1e-10 * expected.norm()) << n << " x " << n;
    }
  }
}

// A singular K (two rows that are the same constraint twice) is no block.
TEST(RowBlocks, RefusesASingularMatrix) {
  for (int n = 2; n <= RowBlocks<3>::maxRows; ++n) {
    Eigen::VectorXd u = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> K = u * u.transpose(), inverse(n, n);
    EXPECT_FALSE(RowBlocks<3>::invert(K.data(), n, inverse.data())) << n;  // rank 1
  }
}

}  // namespace
}  // namespace tether
