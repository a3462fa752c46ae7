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
// The order of the rows is a setting (SweepOrder.h): forward (scene order), reverse,
// shuffled (a new permutation every substep from a generator seeded by the settings, so
// runs repeat exactly), or colour (colour by colour of a graph colouring in which the
// rows of a colour share no moving body, RowColouring.h: the rows of a colour do not
// wait for each other's velocities). Every order converges to the same answer; how fast
// depends on it.
//
// In the colour order the sweep runs on a compact copy of the rows and velocities
// (HotRow.h), gathered at the first iteration after prepare() and written back within
// every iteration; the other orders (latency-bound: a row waits for the velocity the row
// before it wrote, and the copy brings nothing), traced iterations, and a solver never
// prepared (the direct solver's fallback) sweep the Rows themselves. Between iterations
// the Rows and Bodies may be read, not changed.

#include <vector>

#include "physics/solvers/HotRow.h"
#include "physics/solvers/Solver.h"
#include "physics/solvers/SweepOrder.h"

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
  SweepOrder<D> order_{PinnedUnits::LowestColour};

  // The sweep's compact copy of this substep's rows (in sweep order) and velocities.
  std::vector<HotRow<D>> hotRows_;
  std::vector<BodyVelocity<D>> velocities_;
  std::vector<int> positionOf_;  // scratch: where each row went in hotRows_
  // prepare() ran for the colour order: the substep's rows are known and the sweep uses
  // the compact copy.
  bool sweepsCompactCopy_ = false;
  bool hotIsCurrent_ = false;    // hotRows_ and velocities_ hold the rows' and bodies' values
  const Row<D>* hotRowsFrom_ = nullptr;  // the rows and bodies they were gathered from
  const Body<D>* velocitiesFrom_ = nullptr;
  void gatherHot(SolverContext<D>& context);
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
