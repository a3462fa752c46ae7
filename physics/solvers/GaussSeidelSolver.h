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
// take back an impulse it applied too eagerly earlier in the same substep.

#include "physics/solvers/Solver.h"

namespace tether {

template <int D>
class GaussSeidelSolver final : public Solver<D> {
 public:
  const char* name() const override { return "gauss-seidel"; }
  void iterate(SolverContext<D>& context) override;
};

}  // namespace tether
