#pragma once
// Position iterations: after the positions have moved, correct them towards C(x) = 0
// directly, without touching the velocities (the error never enters the impulses).
//
// PositionContext is what a solver's projectPositions() gets: the bodies and every
// constraint that has rows (joints, then contacts, in the order of the rows), so that
// it can build rows at the poses as they are now.
//
// nonlinearGaussSeidelIteration is the default (Box2D 2.4's SolvePositionConstraints):
// each constraint in turn rebuilds its rows at the poses the constraints before it left,
// and moves its bodies by the position impulse that removes a fraction of C,
//   delta = -effectiveMass * positionBeta * C,   x += M^-1 J^T delta,
// with C limited to a largest correction per iteration, and limits (ropes) corrected
// only when violated. The direct solver takes a Newton step over all rows at once
// instead (DirectSolver.h).

#include <algorithm>
#include <array>
#include <span>

#include "physics/constraints/Constraint.h"
#include "physics/solvers/SolverSettings.h"

namespace tether {

template <int D>
struct PositionContext {
  std::span<Body<D>> bodies;
  std::span<const Constraint<D>* const> constraints;
  const SolverSettings& settings;
};

// A row with a position error to remove: an equality, or a limit that is violated.
// Motors, springs and friction have none.
template <int D>
bool hasPositionError(const Row<D>& row) {
  if (setsItsOwnTarget(row) || row.frictionNormalOffset != 0) return false;
  if (row.kind == RowKind::AtMostZero) return row.C > 0.0;
  if (row.kind == RowKind::AtLeastZero) return row.C < 0.0;
  return true;
}

// x += displacement; the rotation turned by the angular displacement (and the world
// inertia updated with it).
template <int D>
void displaceBody(Body<D>& body, const typename Space<D>::Vec& linear, const typename Space<D>::Angular& angular) {
  body.position += linear;
  if (body.rotates()) {
    body.rotation = Space<D>::integrate(body.rotation, angular, 1.0);
    body.updateWorldInertia();
  }
}

template <int D>
void nonlinearGaussSeidelIteration(PositionContext<D>& context) {
  constexpr double positionBeta = 0.2;   // b2_baumgarte in Box2D 2.4
  constexpr double maxCorrection = 0.2;  // b2_maxLinearCorrection, metres
  std::array<Row<D>, Constraint<D>::maxRows> rows;
  for (const Constraint<D>* constraint : context.constraints) {
    constraint->buildRows(context.bodies, rows.data());
    for (int j = 0; j < constraint->rowCount(); ++j) {
      const Row<D>& row = rows[size_t(j)];
      if (!hasPositionError(row)) continue;
      const double C = std::clamp(row.C, -maxCorrection, maxCorrection);
      const double delta = -row.effectiveMass * positionBeta * C;
      displaceBody(context.bodies[size_t(row.bodyA)], row.velocityPerImpulseA * delta, row.angularVelocityPerImpulseA * delta);
      displaceBody(context.bodies[size_t(row.bodyB)], row.velocityPerImpulseB * delta, row.angularVelocityPerImpulseB * delta);
    }
  }
}

}  // namespace tether
