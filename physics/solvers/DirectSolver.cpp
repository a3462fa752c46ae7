#include "physics/solvers/DirectSolver.h"

#include <algorithm>
#include <cmath>

#include "physics/solvers/GaussSeidelSolver.h"
#include "physics/solvers/RowReport.h"

namespace tether {

template <int D>
void DirectSolver<D>::prepare(SolverContext<D>& context) {
  if (!context.settings.projectPositions) {
    Solver<D>::prepare(context);
    return;
  }
  for (Row<D>& row : context.rows) row.bias = baumgarteBias(row.kind, row.C, 0.0, 0.0, context.h);
}

template <int D>
void DirectSolver<D>::warmStart(SolverContext<D>& context) {
  Solver<D>::warmStart(context);
  solved_ = false;
  fallback_ = false;
  projected_ = false;
  positionError_ = PositionError{};
}

// Over constraints, of the norm of C over their equalities and violated limits: the
// largest (when to stop) and the sum of squares (the line search's merit: the Newton
// direction -M^-1 J^T K^-1 C is a descent direction of |C|^2, since its slope is
// C^T J (-M^-1 J^T K^-1 C) = -|C|^2).
template <int D>
PositionError measurePositionError(const PositionContext<D>& context) {
  PositionError error;
  for (const Constraint<D>* constraint : context.constraints) {
    const double e = constraint->positionError(context.bodies);
    error.largest = std::max(error.largest, e);
    error.squares += e * e;
  }
  return error;
}

template <int D>
void DirectSolver<D>::iterate(SolverContext<D>& context) {
  const std::span<Body<D>> bodies = context.bodies;
  if (fallback_) {  // no exact answer this substep: iterate as Gauss-Seidel does
    fallbackSolver_.iterate(context);
    return;
  }
  if (!solved_) {
    solved_ = true;
    if (!exact_.solve(context.rows, bodies, lambda_)) {
      fallback_ = true;
      fallbackSolver_.iterate(context);
      return;
    }
    if (context.trace) {
      jvBefore_.resize(context.rows.size());
      deltas_.resize(context.rows.size());
      for (size_t i = 0; i < context.rows.size(); ++i) jvBefore_[i] = jacobianTimesVelocity<D>(context.rows[i], bodies);
    }
    for (size_t i = 0; i < context.rows.size(); ++i) {
      Row<D>& row = context.rows[i];
      const double delta = lambda_[i] - row.lambda;
      row.lambda = lambda_[i];
      applyImpulse(row, delta, bodies);
      if (context.trace) deltas_[i] = delta;
    }
    if (context.trace) {
      for (size_t i = 0; i < context.rows.size(); ++i) {
        const Row<D>& row = context.rows[i];
        reportRow(context, int(i), row, jvBefore_[i], deltas_[i], row.lambda == row.lower || row.lambda == row.upper,
                  jacobianTimesVelocity<D>(row, bodies));
      }
    }
    return;
  }
  if (context.trace) {
    for (size_t i = 0; i < context.rows.size(); ++i) {
      const Row<D>& row = context.rows[i];
      const double jv = jacobianTimesVelocity<D>(row, bodies);
      reportRow(context, int(i), row, jv, 0.0, false, jv);
    }
  }
}

template <int D>
void DirectSolver<D>::projectPositions(PositionContext<D>& context) {
  using S = Space<D>;
  // Close enough already: round-off in metres (and radians).
  constexpr double tolerance = 1e-12;
  if (projected_) return;
  // Each constraint's error (the norm of its C over equalities and violated limits) is
  // cheaper than its rows: most substeps end here.
  const PositionError before = positionError_.largest >= 0.0 ? positionError_ : measurePositionError(context);
  projected_ = before.largest <= tolerance;
  if (projected_) return;
  size_t count = 0;
  for (const Constraint<D>* constraint : context.constraints) count += size_t(constraint->rowCount());
  positionRows_.resize(count);
  size_t next = 0;
  for (const Constraint<D>* constraint : context.constraints) {
    constraint->buildRows(context.bodies, positionRows_.data() + next);
    next += size_t(constraint->rowCount());
  }
  // Singular (a straight chain between two pins): no Newton step; the poses stay.
  if (!exact_.solvePositions(positionRows_, context.bodies, positionDelta_)) {
    projected_ = true;
    return;
  }
  // x += M^-1 J^T delta, summed per body and applied once.
  linearShift_.assign(context.bodies.size(), S::zeroVec());
  angularShift_.assign(context.bodies.size(), S::zeroAngular());
  for (size_t r = 0; r < count; ++r) {
    const Row<D>& row = positionRows_[r];
    const double delta = positionDelta_[r];
    if (delta == 0.0) continue;
    linearShift_[size_t(row.bodyA)] += row.velocityPerImpulseA * delta;
    angularShift_[size_t(row.bodyA)] += row.angularVelocityPerImpulseA * delta;
    linearShift_[size_t(row.bodyB)] += row.velocityPerImpulseB * delta;
    angularShift_[size_t(row.bodyB)] += row.angularVelocityPerImpulseB * delta;
  }
  // The step, or a fraction of it, only where it makes |C| smaller.
  posesBefore_.assign(context.bodies.begin(), context.bodies.end());
  double fraction = 1.0;
  for (int halvings = 0; halvings <= maxHalvings; ++halvings, fraction *= 0.5) {
    for (size_t b = 0; b < context.bodies.size(); ++b) {
      Body<D>& body = context.bodies[b];
      if (body.isStatic()) continue;
      displaceBody(body, fraction * linearShift_[b], fraction * angularShift_[b]);
    }
    const PositionError after = measurePositionError(context);
    if (after.squares < before.squares) {
      positionError_ = after;
      projected_ = after.largest <= tolerance;
      return;
    }
    std::copy(posesBefore_.begin(), posesBefore_.end(), context.bodies.begin());
  }
  projected_ = true;  // no step along the Newton direction helps: the poses stay
}

template class DirectSolver<2>;
template class DirectSolver<3>;

}  // namespace tether
