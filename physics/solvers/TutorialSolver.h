#pragma once
// The course tutorial's constraint loop as written (../shared/TUTORIAL_MODE.md), so a
// student can check their coursework against it. Per iteration, for each rod in scene
// order, with the tutorial's PositionConstraint::UpdateConstraint:
//
//   constraint dt  = h / iterations          (the framework divides dt by the count)
//   constraintMass = inverseMassA + inverseMassB      (linear only: no inertia term)
//   bias           = -(0.01 / constraint dt) * offset,   offset = length - distance = -C
//   lambda         = -(J v + bias) / constraintMass
//   v_A, v_B      += M^-1 J^T lambda  (linear velocities only)
//
// Every iteration applies its own lambda: nothing is accumulated, clamped or warm
// started. (A rope's lambda is clamped per iteration, so that it still cannot push.)
// The settings' beta is ignored: the tutorial's bias factor is 0.01.
//
// Rows the tutorial has no counterpart for (springs, motors, a mouse grab) are solved the
// way they mean under every solver, in the tutorial's linear-only terms:
//   a soft row (gamma > 0, RowTargets.h) keeps its spring: lambda = -(J v + b + gamma
//     lambda_sum) / (constraintMass + gamma), lambda_sum the impulse of its iterations so
//     far (gamma = 0 for the tutorial's rods: the formula above);
//   a row's bounds hold for the sum of its iterations as well as for each one, so a
//     motor's torque or a grab's force is never exceeded over the step (the tutorial's
//     own bounds, 0 or infinite, are met by the per-iteration clamp already).
// Angular terms stay out, so a grab away from a body's centre pulls it without turning it.

#include "physics/solvers/Solver.h"

namespace tether {

template <int D>
class TutorialSolver final : public Solver<D> {
 public:
  static constexpr double biasFactor = 0.01;

  const char* name() const override { return "tutorial"; }
  void prepare(SolverContext<D>& context) override;
  // The tutorial's loop starts every step from lambda = 0.
  bool warmStarts() const override { return false; }
  void iterate(SolverContext<D>& context) override;
  int splitImpulseIterations(const SolverSettings&) const override { return 0; }  // its own stabilisation
};

}  // namespace tether
