#pragma once
// Projected Gauss-Seidel, also called sequential impulse (Catto, "Iterative Dynamics
// with Temporal Coherence", GDC 2005; the tutorial's iterative solver). Each row in
// turn sees the velocities the rows before it have just written:
//
//   delta lambda = -effectiveMass (J v + b)
//   lambda'      = clamp(lambda + delta lambda, lower, upper)   clamp the accumulated
//   v           += M^-1 J^T (lambda' - lambda)                  impulse, not the delta
//
// Clamping the accumulated lambda (not each increment) is what lets a rope or a contact
// take back an impulse it applied too eagerly earlier in the same substep; with
// accumulate off each increment is clamped instead, to show why that matters.
//
// The order of the rows is a setting: forward (scene order), reverse, or shuffled
// (a new permutation every substep from a generator seeded by the settings, so runs
// repeat exactly). Every order converges to the same answer; how fast depends on it.

#include <random>
#include <vector>

#include "physics/solvers/Solver.h"

namespace tether {

template <int D>
class GaussSeidelSolver : public Solver<D> {
 public:
  const char* name() const override { return "gauss-seidel"; }
  void prepare(SolverContext<D>& context) override;
  void iterate(SolverContext<D>& context) override;
  // The shuffled order's generator: whether seeded, the seed, the Mersenne twister's words.
  void saveState(std::vector<double>& out) const override;
  void restoreState(std::span<const double> in) override;

 private:
  std::vector<int> order_;  // empty: forward
  std::mt19937 shuffle_{1};
  unsigned seed_ = 0;
  bool seeded_ = false;
};

// Gauss-Seidel velocity iterations with no bias, then nonlinear Gauss-Seidel position
// iterations (Box2D 2.4's SolvePositionConstraints, Jolt's position steps): the position
// error is removed at the position level and never enters the impulses.
template <int D>
class PositionProjectionSolver final : public GaussSeidelSolver<D> {
 public:
  const char* name() const override { return "position-projection"; }
  void prepare(SolverContext<D>& context) override;
  int positionIterations(const SolverSettings& settings) const override { return settings.positionIterations; }
};

}  // namespace tether
