#pragma once
// XPBD, extended position-based dynamics (Macklin, Mueller and Chentanez, "XPBD", 2016;
// Mueller et al., "Detailed Rigid Body Simulation with Extended Position Based
// Dynamics", 2020), with small steps: many substeps, one iteration each (Macklin et al.,
// "Small Steps in Physics Simulation", 2019).
//
// Each row is projected at the position level, with compliance alpha (metres per
// newton; 0 is rigid) and alpha~ = alpha / h^2:
//
//   delta lambda_pos = -(C(x) + alpha~ lambda_pos) / (K + alpha~)
//
// written here in velocity form over the same rows: the positions the substep will
// reach are x + h v, so C(x + h v) ~ C + h J v with J and C from the start of the
// substep (the constraint linearised there, which small substeps keep accurate), and a
// position change K^-1 delta lambda_pos is the velocity change delta lambda_pos / h.
// lambda_pos starts from 0 every substep (XPBD does not warm start). The row's lambda is
// reported as an impulse, lambda_pos / h, like every other solver's.

#include "physics/solvers/Solver.h"

namespace tether {

template <int D>
class XpbdSolver final : public Solver<D> {
 public:
  const char* name() const override { return "xpbd"; }
  void prepare(SolverContext<D>& context) override;
  // Each substep starts from lambda = 0 (XPBD has no warm start).
  bool warmStarts() const override { return false; }
  void iterate(SolverContext<D>& context) override;
  int splitImpulseIterations(const SolverSettings&) const override { return 0; }  // its own stabilisation
};

}  // namespace tether
