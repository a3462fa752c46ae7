#pragma once
// The exact solution of a substep's rows: the impulses lambda that make every row's
// velocity equation hold at once,
//
//   K (lambda - lambda0) = -(J v + b),   K = J M^-1 J^T,
//
// from the current velocities v and the impulses lambda0 already applied, with the
// bounds lower <= lambda <= upper of ropes and limits enforced by an active set: a row
// whose lambda leaves its bounds is fixed at the bound and the rest solved again; a row
// at a bound is freed again when its velocity would pull it back inside (Baraff 1994).
//
// K is sparse: K_ij is non-zero only when rows i and j share a moving body. It is
// assembled from the rows' blocks, K_ij = sum over shared bodies of J_i M^-1 J_j^T, and
// factored by a sparse LDL^T with a fill-reducing ordering (Eigen's SimplicialLDLT with
// AMD). For a chain, K is tridiagonal, and for any tree of joints the ordering
// eliminates from the leaves without fill (Baraff 1996): the cost grows linearly with
// the number of rows.

#include <Eigen/SparseCholesky>

#include <memory>
#include <span>
#include <vector>

#include "physics/constraints/Row.h"

namespace tether {

template <int D>
class ExactRowSolve {
 public:
  // lambda (output): the exact accumulated impulse of every row. Bodies are not changed.
  // Returns false when K is singular (redundant rows: no unique exact answer) or could
  // not be factored; lambda is then meaningless.
  bool solve(std::span<const Row<D>> rows, std::span<const Body<D>> bodies, std::vector<double>& lambda);

 private:
  void assemble(std::span<const Row<D>> rows, std::span<const Body<D>> bodies);
  bool solveWithBounds(std::span<const Row<D>> rows, const Eigen::VectorXd& residual, const std::vector<double>& lower,
                       const std::vector<double>& upper, std::vector<double>& lambda);

  // Per body, the rows acting on it (bodies that move only); rebuilt each solve.
  std::vector<std::vector<int>> rowsOfBody_;
  std::vector<Eigen::Triplet<double>> triplets_;
  Eigen::SparseMatrix<double> K_;
  // Eigen's factorisations cannot be moved; held by pointer so a World can be.
  std::unique_ptr<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>> factor_;
};

}  // namespace tether
