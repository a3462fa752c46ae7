#pragma once
// The row update every iterative solver ends with. Each solver computes a row's
// increment delta lambda its own way (Gauss-Seidel: -m (J v + b + gamma lambda);
// Jacobi: omega times that, against the J v of the iteration's start; soft step: with
// its mass and impulse scales; XPBD: with its compliance). What it does with the
// increment is the same for all of them, and lives here:
//
//   friction   |lambda| <= mu lambda_normal, from the contact's normal row (limitFriction)
//   clamp      accumulate on:  lambda' = clamp(lambda + delta, lower, upper)
//              accumulate off: lambda' = lambda + clamp(delta, lower, upper)
//   impulse    v += M^-1 J^T (lambda' - lambda)
//   trace      the row's record, when a sink listens
//
// Clamping the accumulated lambda, not each increment, is what lets a rope or a contact
// take back an impulse it applied too eagerly earlier in the same substep (Catto,
// "Iterative Dynamics with Temporal Coherence", GDC 2005); the `accumulate` setting
// turns it off to show why it matters, under every solver that uses this update.
// (The tutorial solver keeps the course's own loop, linear parts only.)

#include <algorithm>
#include <span>

#include "physics/solvers/RowReport.h"

namespace tether {

// A row's lambda after the clamp, the impulse that added, and whether the clamp acted.
struct ClampedLambda {
  double lambda = 0.0;
  double applied = 0.0;  // lambda' - lambda, the impulse to apply
  bool clamped = false;
};

inline ClampedLambda clampLambda(double lambda, double increment, double lower, double upper, bool accumulate) {
  if (accumulate) {
    const double unclamped = lambda + increment;
    const double clamped = std::clamp(unclamped, lower, upper);
    return {clamped, clamped - lambda, clamped != unclamped};
  }
  // The increment alone, as if this iteration were the first.
  const double clamped = std::clamp(increment, lower, upper) + lambda;
  return {clamped, clamped - lambda, clamped != increment + lambda};
}

// Row i of rows (Rows, or the sweep's compact HotRows) takes its increment: its friction
// bounds, the clamp, the impulse on the velocities of its bodies (Bodies, or compact
// BodyVelocities, indexed by the row's bodyA and bodyB). Always inlined: it is the body
// of every solver's inner loop, which a call per row would slow by half.
template <class RowType, class Velocities>
[[gnu::always_inline]] inline ClampedLambda clampAndApply(std::span<RowType> rows, size_t i, double increment, bool accumulate,
                            std::span<Velocities> bodies) {
  limitFriction(rows, i);
  RowType& row = rows[i];
  const ClampedLambda next = clampLambda(row.lambda, increment, row.lower, row.upper, accumulate);
  row.lambda = next.lambda;
  applyImpulse(row, next.applied, bodies[size_t(row.bodyA)], bodies[size_t(row.bodyB)]);
  return next;
}

// What the trace calls J v after the update: measured from the new velocities, or (for
// Jacobi, whose other rows' changes arrive in the same iteration) the row's own change.
enum class JvAfter { Measured, OwnChangeOnly };

// The update on the world's rows and bodies, reported to the trace when one listens.
// jv is J v as the solver saw it; accumulate is context.settings.accumulate, read once
// per sweep by the caller (not once per row through the reference). Inlined like
// clampAndApply (the report, when traced, stays a call).
template <int D>
[[gnu::always_inline]] inline void updateRow(SolverContext<D>& context, size_t i, double jv, double increment, bool accumulate,
               JvAfter after = JvAfter::Measured) {
  const ClampedLambda next = clampAndApply(context.rows, i, increment, accumulate, context.bodies);
  if (context.trace) {
    const Row<D>& row = context.rows[i];
    const double jvAfter = after == JvAfter::Measured ? jacobianTimesVelocity<D>(row, context.bodies)
                                                      : jv + next.applied / row.effectiveMass;
    reportRow(context, int(i), row, jv, next.applied, next.clamped, jvAfter);
  }
}

}  // namespace tether
