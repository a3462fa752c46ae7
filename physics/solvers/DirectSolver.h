#pragma once
// The direct (global) solver: every row of the substep solved at once and exactly
// (ExactRowSolve: sparse K = J M^-1 J^T, LDL^T, an active set for bounded rows). The
// first iteration of a substep does all the work; later iterations find nothing left
// (their delta lambda is 0). It is the reference the iterative solvers are measured
// against, and with its linear cost on chains and trees a real option for long ones.
// When K is singular (redundant rows) there is no exact answer: that substep falls back
// to Gauss-Seidel iterations.
//
// An exact velocity solve still lets the positions drift: x + h v leaves the rows'
// tangent plane, by about h^2 |v|^2 / L per step, which tears a fast whip. So after the
// positions move, Newton steps project them back onto C(x) = 0 (the global form of
// Box2D 2.4's position iterations): rows built at the poses as they are, the same
// exact solve at the position level, K delta = -C, then x += M^-1 J^T delta, until
// max |C| is at round-off or maxNewtonSteps steps are done. Only the positions move;
// projectPositions (on by default) turns it off.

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
  // Newton steps per substep, at most: most substeps need one or two (the first finds
  // max |C| at round-off and the rest do nothing); a whip cracking needs more.
  static constexpr int maxNewtonSteps = 10;
  int positionIterations(const SolverSettings& settings) const override {
    return settings.projectPositions ? maxNewtonSteps : 0;
  }
  // One Newton step of all rows at once.
  void projectPositions(PositionContext<D>& context) override;
  // The fallback's shuffled order, when it has one.
  void saveState(std::vector<double>& out) const override { fallbackSolver_.saveState(out); }
  void restoreState(std::span<const double> in) override { fallbackSolver_.restoreState(in); }

 private:
  ExactRowSolve<D> exact_;
  std::vector<double> lambda_, jvBefore_, deltas_;
  // The Newton steps': rows at the current poses, their deltas, each body's displacement.
  bool projected_ = false;  // this substep's poses are on C(x) = 0 (or cannot get closer)
  std::vector<Row<D>> positionRows_;
  std::vector<double> positionDelta_;
  std::vector<typename Space<D>::Vec> linearShift_;
  std::vector<typename Space<D>::Angular> angularShift_;
  bool solved_ = false;
  // K singular (redundant rows, no unique answer): this substep iterates with
  // Gauss-Seidel instead, which finds a least-squares-like compromise.
  bool fallback_ = false;
  GaussSeidelSolver<D> fallbackSolver_;
};

}  // namespace tether
