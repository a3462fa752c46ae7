#include "physics/solvers/DirectSolver.h"

#include "physics/solvers/GaussSeidelSolver.h"
#include "physics/solvers/RowReport.h"

namespace tether {

template <int D>
void DirectSolver<D>::warmStart(SolverContext<D>& context) {
  Solver<D>::warmStart(context);
  solved_ = false;
  fallback_ = false;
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

template class DirectSolver<2>;
template class DirectSolver<3>;

}  // namespace tether
