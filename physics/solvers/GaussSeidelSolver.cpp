#include "physics/solvers/GaussSeidelSolver.h"

#include <algorithm>

namespace tether {

namespace {

// One sweep over the rows, each solved against the velocities the rows before it left:
//   lambda* = lambda - m_eff (J v + b),  lambda = clamp(lambda*, lower, upper),
//   v += M^-1 J^T (lambda - lambda_old).
// Traced is a compile-time switch, so the untraced loop has no trace code in it.
template <bool Traced, int D>
void sweep(SolverContext<D>& context) {
  const std::span<Body<D>> bodies = context.bodies;
  for (size_t i = 0; i < context.rows.size(); ++i) {
    Row<D>& row = context.rows[i];
    const double jv = jacobianTimesVelocity<D>(row, bodies);
    const double unclamped = row.lambda - row.effectiveMass * (jv + row.bias);
    const double clamped = std::clamp(unclamped, row.lower, row.upper);
    const double deltaLambda = clamped - row.lambda;
    row.lambda = clamped;
    applyImpulse(row, deltaLambda, bodies);
    if constexpr (Traced) {
      RowIterationRecord record;
      record.row = int(i);
      record.C = row.C;
      record.jvBefore = jv;
      record.bias = row.bias;
      record.effectiveMass = row.effectiveMass;
      record.deltaLambda = deltaLambda;
      record.lambda = row.lambda;
      record.lower = row.lower;
      record.upper = row.upper;
      record.clamped = clamped != unclamped;
      record.jvAfter = jacobianTimesVelocity<D>(row, bodies);
      context.trace->record(context.where, record);
    }
  }
}

}  // namespace

template <int D>
void GaussSeidelSolver<D>::iterate(SolverContext<D>& context) {
  if (context.trace) sweep<true>(context);
  else sweep<false>(context);
}

template class GaussSeidelSolver<2>;
template class GaussSeidelSolver<3>;

}  // namespace tether
