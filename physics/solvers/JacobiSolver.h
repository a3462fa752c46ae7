#pragma once
// Projected Jacobi: every row computes its update from the same velocities (those at the
// start of the iteration), then all updates are applied together, scaled by a
// relaxation factor omega:
//
//   delta lambda_i = -omega effectiveMass_i (J_i v + b_i)   for all i, from one v
//   lambda_i'      = clamp(lambda_i + delta lambda_i, lower_i, upper_i)
//   v             += sum_i M^-1 J_i^T (lambda_i' - lambda_i)
//
// Rows do not see each other's work within an iteration, so neighbours on a chain both
// correct the same error and overshoot unless omega is below about 1 / (rows per body);
// it converges more slowly than Gauss-Seidel, but its rows are independent (parallel).

#include <vector>

#include "physics/solvers/Solver.h"

namespace tether {

template <int D>
class JacobiSolver final : public Solver<D> {
 public:
  const char* name() const override { return "jacobi"; }
  // Split impulse by default. Under Baumgarte with warm starting, the bias impulse that
  // corrects C ends up in lambda and the next warm start applies it again; Jacobi's slow
  // convergence takes out only part of it per step, and on a damped hanging chain the
  // stale pushes keep it swinging for ever (4 J after 200 s at 20 iterations), at any
  // omega that is also safe on a grid. With split impulse the correction never enters
  // lambda, and it rests on the exact answer. ("baumgarte" still shows the failure.)
  Stabilisation automaticStabilisation() const override { return Stabilisation::Split; }
  void iterate(SolverContext<D>& context) override;

 private:
  std::vector<double> jv_;  // J v of every row at the start of the iteration
};

}  // namespace tether
