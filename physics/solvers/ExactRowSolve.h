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
// K is sparse (ConstraintMatrix: its pattern kept while the rows join the same bodies).
// When the rows' graph has no loop (chains, ropes, trees, a bridge between two pins) it
// is factored by TreeElimination, in time linear in the rows; otherwise (a crate on a
// bridge, contacts between links, a grid) by Eigen's sparse LDL^T (SimplicialLDLT) with
// a fill-reducing ordering (AMD) analysed once per pattern.
//
// The same solve at the position level (solvePositions) is a Newton step on C(x) = 0:
// K delta = -C, the poses then moved by M^-1 J^T delta.

#include <Eigen/SparseCholesky>

#include <memory>
#include <span>
#include <vector>

#include "physics/constraints/Row.h"
#include "physics/solvers/ConstraintMatrix.h"
#include "physics/solvers/TreeElimination.h"

namespace tether {

template <int D>
class ExactRowSolve {
 public:
  // lambda (output): the exact accumulated impulse of every row. Bodies are not changed.
  // Returns false when K is singular (redundant rows: no unique exact answer) or could
  // not be factored; lambda is then meaningless.
  bool solve(std::span<const Row<D>> rows, std::span<const Body<D>> bodies, std::vector<double>& lambda);

  // delta (output): the position impulses of one Newton step towards C(x) = 0 for the
  // rows with a position error (equalities; limits and contacts only when violated, and
  // then only pulling or pushing as they may), K delta = -C; motors, springs and friction
  // take none. The rows must be built at the poses to correct. Returns false as solve().
  bool solvePositions(std::span<const Row<D>> rows, std::span<const Body<D>> bodies, std::vector<double>& delta);

  // Whether the last solve eliminated along the tree (no loops) or used the sparse LDL^T.
  bool usedTreeElimination() const { return useTree() || K_.size() == 0; }
  // Which one to use; by default the tree when there is one (tests compare the two).
  void setTreeEliminationAllowed(bool allowed) {
    treeAllowed_ = allowed;
    analysed_ = false;  // the other factorisation analyses the pattern at the next solve
  }

 private:
  void prepareMatrix(std::span<const Row<D>> rows, std::span<const Body<D>> bodies);
  bool solveWithBounds(std::span<const Row<D>> rows, std::span<const double> start, std::vector<double>& lambda);
  bool factor();
  void solveFactored(std::span<const double> b, std::span<double> x);
  bool useTree() const { return treeAllowed_ && !K_.treeOrder().empty(); }

  ConstraintMatrix<D> K_;
  TreeElimination tree_;
  bool treeAllowed_ = true;
  bool analysed_ = false;
  // Eigen's factorisations cannot be moved; held by pointer so a World can be.
  Eigen::SparseMatrix<double> sparseK_;
  std::unique_ptr<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>> sparse_;
  Eigen::VectorXd sparseRhs_, sparseSolution_;
  // Per solve, by row: the residual J v + b (or C), the bounds, the active set, and
  // scratch for the system with fixed rows (kept to avoid allocating in a step).
  std::vector<double> residual_, lower_, upper_, start_, normalBefore_;
  std::vector<double> system_, rhs_, delta_, fixedDelta_, product_;
  std::vector<char> fixed_;
};

}  // namespace tether
