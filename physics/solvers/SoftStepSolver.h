#pragma once
// Soft step (Catto, "Solver2D" 2024 and Box2D v3): substeps, soft constraints, and a
// relax pass. A rigid row is treated as a stiff damped spring of frequency f (hertz)
// and damping ratio zeta; with omega = 2 pi f and the substep h,
//
//   a1 = 2 zeta + h omega,   a2 = h omega a1,   a3 = 1 / (1 + a2)
//   bias rate  = omega / a1          (the velocity target is -bias rate * C)
//   mass scale = a2 a3,   impulse scale = a3
//   delta lambda = -effectiveMass mass scale (J v + bias rate C) - impulse scale lambda
//
// so the error decays like a critically damped spring instead of by a fixed fraction
// per substep, which stays stable at any step rate below the Nyquist limit. After the
// positions move, relax iterations solve J v = 0 with no bias, taking out the velocity
// the bias added (it has done its work on the positions). A slack rope keeps the
// speculative target C / h. (Restitution applies to contacts, which do not exist yet.)
// The hertz used is at most a quarter of the substep rate (as Box2D v3 limits contacts);
// with more substeps the soft row approaches the rigid one.
// A joint's equality rows are solved together, with the joint's whole K (RowBlocks.h),
// in both passes, as Box2D v3 solves its point joints: softened row by row, a loaded
// joint stretches about twice as far.
// The blocks are swept in the settings' order (SweepOrder.h), in both passes; in the
// colour order a block takes its joint's colour as Box2D v3 colours its joints (pins to
// static bodies last), and soft step then follows Box2D v3's own runs. (Shuffled: the
// relax pass, prepared again at the moved poses, draws a permutation of its own.)

#include <vector>

#include "physics/solvers/RowBlocks.h"
#include "physics/solvers/Solver.h"
#include "physics/solvers/SweepOrder.h"

namespace tether {

template <int D>
class SoftStepSolver final : public Solver<D> {
 public:
  const char* name() const override { return "soft-step"; }
  void prepare(SolverContext<D>& context) override;
  void iterate(SolverContext<D>& context) override;
  int splitImpulseIterations(const SolverSettings&) const override { return 0; }  // its own stabilisation
  int relaxIterations(const SolverSettings& settings) const override { return settings.iterations; }
  void relax(SolverContext<D>& context) override;
  // The shuffled order's generator, once it has drawn (nothing before).
  void saveState(std::vector<double>& out) const override;
  void restoreState(std::span<const double> in) override;

 private:
  template <bool UseBias>
  void sweep(SolverContext<D>& context);
  template <bool UseBias>
  void solveRow(SolverContext<D>& context, size_t i, bool accumulate);
  template <bool UseBias>
  void solveBlock(SolverContext<D>& context, const RowBlock& block, bool accumulate);
  RowBlocks<D> blocks_;
  SweepOrder<D> order_{PinnedUnits::LastColours};  // of the blocks; pins last, as Box2D v3
  std::vector<double> massScale_, impulseScale_;  // per row: soft, or 1 and 0 for a speculative row
};

}  // namespace tether
