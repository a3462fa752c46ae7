#pragma once
// Warm starting (Catto, "Iterative Dynamics with Temporal Coherence", GDC 2005): a row
// starts each substep from the impulse it ended the last one with, so an iterative
// solver begins close to the answer when the motion is smooth (a chain at rest carries
// its weight from the first iteration). In three places of the substep, all here:
//
//   load   as the rows are built: lambda = the constraint's stored impulse (0 when warm
//          starting is off, or for a solver without it: XPBD, the tutorial's loop)
//   apply  before the first iteration: v += M^-1 J^T lambda, so the velocities agree
//          with the impulses the rows start from
//   store  after the positions move: the substep's lambda kept in the constraint for the
//          next substep, and summed over the step's substeps (the impulse the state file
//          reports)

#include <span>

#include "physics/constraints/Constraint.h"

namespace tether {

template <int D>
void loadWarmStart(const Constraint<D>& constraint, Row<D>* rows, bool warm) {
  for (int j = 0; j < constraint.rowCount(); ++j) rows[j].lambda = warm ? constraint.accumulatedImpulse()[j] : 0.0;
}

template <int D>
void applyWarmStart(std::span<const Row<D>> rows, std::span<Body<D>> bodies) {
  for (const Row<D>& row : rows) {
    if (row.lambda != 0.0) applyImpulse(row, row.lambda, bodies);
  }
}

template <int D>
void storeWarmStart(Constraint<D>& constraint, const Row<D>* rows, bool firstSubstep) {
  for (int j = 0; j < constraint.rowCount(); ++j) {
    constraint.accumulatedImpulse()[j] = rows[j].lambda;
    const double before = firstSubstep ? 0.0 : constraint.lastStepImpulse()[j];
    constraint.lastStepImpulse()[j] = before + rows[j].lambda;
  }
}

}  // namespace tether
