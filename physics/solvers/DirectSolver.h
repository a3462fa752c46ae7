#pragma once
// The direct (global) solver: every row of the substep solved at once and exactly
// (ExactRowSolve: sparse K = J M^-1 J^T, LDL^T, an active set for bounded rows). The
// first iteration of a substep does all the work; later iterations find nothing left
// (their delta lambda is 0). It is the reference the iterative solvers are measured
// against, and with its linear cost on chains and trees a real option for long ones.
// When K is singular (redundant rows) there is no exact answer: that substep falls back
// to Gauss-Seidel iterations.

#include <vector>

#include "physics/solvers/ExactRowSolve.h"
#include "physics/solvers/GaussSeidelSolver.h"
#include "physics/solvers/Solver.h"

namespace tether {

template <int D>
class DirectSolver final : public Solver<D> {
 public:
  const char* name() const override { return "direct"; }
  void warmStart(SolverContext<D>& context) override;
  void iterate(SolverContext<D>& context) override;
  // The fallback's shuffled order, when it has one.
  void saveState(std::vector<double>& out) const override { fallbackSolver_.saveState(out); }
  void restoreState(std::span<const double> in) override { fallbackSolver_.restoreState(in); }

 private:
  ExactRowSolve<D> exact_;
  std::vector<double> lambda_, jvBefore_, deltas_;
  bool solved_ = false;
  // K singular (redundant rows, no unique answer): this substep iterates with
  // Gauss-Seidel instead, which finds a least-squares-like compromise.
  bool fallback_ = false;
  GaussSeidelSolver<D> fallbackSolver_;
};

}  // namespace tether
