#include "physics/solvers/XpbdSolver.h"

#include "physics/solvers/RowUpdate.h"

namespace tether {

template <int D>
void XpbdSolver<D>::prepare(SolverContext<D>& context) {
  // The velocity target that projects C(x + h v) to zero: b = C / h (a slack limit's
  // speculative target is the same expression).
  for (Row<D>& row : context.rows) row.bias = row.C / context.h;
}

template <int D>
void XpbdSolver<D>::iterate(SolverContext<D>& context) {
  const std::span<Body<D>> bodies = context.bodies;
  const double h = context.h;
  const double alphaTilde = context.settings.compliance / (h * h);
  const bool accumulate = context.settings.accumulate;
  for (size_t i = 0; i < context.rows.size(); ++i) {
    const Row<D>& row = context.rows[i];
    if (row.effectiveMass == 0.0) continue;  // nothing can move along it (a released rope)
    const double jv = jacobianTimesVelocity<D>(row, bodies);
    // 1 / effectiveMass is K + gamma for a spring row (RowTargets.h), K otherwise.
    const double K = row.effectiveMass > 0.0 ? 1.0 / row.effectiveMass : 0.0;
    // The scene's compliance softens the position rows; motors, springs and bounces keep
    // their own targets.
    const double alpha = row.keepsBias ? 0.0 : alphaTilde;
    // C(x + h v) + alpha~ lambda_pos, over (K + alpha~), in position units; divided by h
    // this is delta lambda = -(J v + b + (gamma + alpha~) lambda) / (K + alpha~).
    const double deltaPosition = -(h * rowVelocityError(row, jv) + alpha * row.lambda * h) / (K + alpha);
    updateRow(context, i, jv, deltaPosition / h, accumulate);
  }
}

template class XpbdSolver<2>;
template class XpbdSolver<3>;

}  // namespace tether
