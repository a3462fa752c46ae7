#include "physics/solvers/JacobiSolver.h"

#include <algorithm>

#include "physics/solvers/RowReport.h"

namespace tether {

template <int D>
void JacobiSolver<D>::iterate(SolverContext<D>& context) {
  const std::span<Body<D>> bodies = context.bodies;
  const double omega = context.settings.relaxation;
  jv_.resize(context.rows.size());
  for (size_t i = 0; i < context.rows.size(); ++i) jv_[i] = jacobianTimesVelocity<D>(context.rows[i], bodies);
  for (size_t i = 0; i < context.rows.size(); ++i) {
    limitFriction(context.rows, i);
    Row<D>& row = context.rows[i];
    const double unclamped = row.lambda - omega * row.effectiveMass * rowVelocityError(row, jv_[i]);
    const double clamped = std::clamp(unclamped, row.lower, row.upper);
    const double deltaLambda = clamped - row.lambda;
    row.lambda = clamped;
    applyImpulse(row, deltaLambda, bodies);
    // J v after: this row's own change only; the others arrive in the same iteration.
    if (context.trace) {
      reportRow(context, int(i), row, jv_[i], deltaLambda, clamped != unclamped, jv_[i] + deltaLambda / row.effectiveMass);
    }
  }
}

template class JacobiSolver<2>;
template class JacobiSolver<3>;

}  // namespace tether
