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
// projectPositions (on by default) turns it off. A Newton step is taken only where it
// makes |C| (over constraints, squared) smaller: far from C = 0, or where K is nearly
// singular (a straight chain), the linear model overshoots, so the step is halved until
// it helps (a backtracking line search, Nocedal and Wright, "Numerical Optimization",
// ch. 3), and after maxHalvings halvings the poses stay as they were: the projection
// never makes the error larger than the velocity solve left it.

#include <vector>

#include "physics/solvers/ExactRowSolve.h"
#include "physics/solvers/GaussSeidelSolver.h"
#include "physics/solvers/Solver.h"

namespace tether {

// The Newton projection's measure of the poses, over constraints (each constraint's |C|
// is the norm of its C over equalities and violated limits).
struct PositionError {
  double largest = -1.0;  // max over constraints of |C| (< 0: not measured)
  double squares = 0.0;   // sum over constraints of |C|^2
};

template <int D>
class DirectSolver final : public Solver<D> {
 public:
  const char* name() const override { return "direct"; }
  // With the Newton projection on, the velocity rows carry no Baumgarte bias: the
  // projection removes C itself, and only where that makes max |C| smaller. (An exact
  // answer to the bias target beta C / h where K is nearly singular, the tutorial's
  // straight bridge of rods all too short, is an enormous velocity: max |C| went from 10
  // to 5e4 in a few steps.) A slack limit keeps its speculative target C / h. With the
  // projection off, the settings' stabilisation, as every solver.
  void prepare(SolverContext<D>& context) override;
  void warmStart(SolverContext<D>& context) override;
  void iterate(SolverContext<D>& context) override;
  // Newton steps per substep, at most: most substeps need one or two (the first finds
  // max |C| at round-off and the rest do nothing); a whip cracking needs more.
  static constexpr int maxNewtonSteps = 10;
  int positionIterations(const SolverSettings& settings) const override {
    return settings.projectPositions ? maxNewtonSteps : 0;
  }
  // Split impulse: one exact solve of the position rows; none with the projection on
  // (the Newton steps are the position correction).
  int splitImpulseIterations(const SolverSettings& settings) const override {
    return !settings.projectPositions && this->stabilisation(settings) == Stabilisation::Split ? 1 : 0;
  }
  // One Newton step of all rows at once.
  void projectPositions(PositionContext<D>& context) override;
  // Halvings of a Newton step that makes |C| larger, before the step is given up: near a
  // singular K the step is as long as 1 / (smallest pivot), up to 1e8 times too long.
  static constexpr int maxHalvings = 30;
  // The fallback's shuffled order, when it has one.
  void saveState(std::vector<double>& out) const override { fallbackSolver_.saveState(out); }
  void restoreState(std::span<const double> in) override { fallbackSolver_.restoreState(in); }

 private:
  ExactRowSolve<D> exact_;
  std::vector<double> lambda_, jvBefore_, deltas_;
  // The Newton steps': rows at the current poses, their deltas, each body's displacement.
  bool projected_ = false;  // this substep's poses are on C(x) = 0 (or cannot get closer)
  PositionError positionError_;  // at the poses after the last Newton step
  std::vector<Body<D>> posesBefore_;  // the bodies before a Newton step, to take it back
  std::vector<Row<D>> positionRows_;
  std::vector<double> positionDelta_;
  std::vector<typename Space<D>::Vec> linearShift_;
  std::vector<typename Space<D>::Angular> angularShift_;
  bool solved_ = false;
  const Row<D>* solvedRows_ = nullptr;  // the rows solved_ is for (the substep's, or split impulse's)
  // K singular (redundant rows, no unique answer): this substep iterates with
  // Gauss-Seidel instead, which finds a least-squares-like compromise.
  bool fallback_ = false;
  GaussSeidelSolver<D> fallbackSolver_;
};

}  // namespace tether
