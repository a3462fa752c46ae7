#include "physics/solvers/DirectSolver.h"

#include <algorithm>
#include <cmath>

#include "physics/solvers/GaussSeidelSolver.h"
#include "physics/solvers/RowReport.h"

namespace tether {

template <int D>
void DirectSolver<D>::warmStart(SolverContext<D>& context) {
  Solver<D>::warmStart(context);
  solved_ = false;
  fallback_ = false;
  projected_ = false;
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
  size_t count = 0;
  double largest = 0.0;
  for (const Constraint<D>* constraint : context.constraints) {
    count += size_t(constraint->rowCount());
    largest = std::max(largest, constraint->positionError(context.bodies));
  }
  projected_ = largest <= tolerance;
  if (projected_) return;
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
  for (size_t b = 0; b < context.bodies.size(); ++b) {
    Body<D>& body = context.bodies[b];
    if (body.isStatic()) continue;
    displaceBody(body, linearShift_[b], angularShift_[b]);
  }
}

template class DirectSolver<2>;
template class DirectSolver<3>;

}  // namespace tether
