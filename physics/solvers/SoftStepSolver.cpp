#include "physics/solvers/SoftStepSolver.h"

#include <algorithm>
#include <cmath>

#include "physics/solvers/RowUpdate.h"

namespace tether {

template <int D>
void SoftStepSolver<D>::prepare(SolverContext<D>& context) {
  const double h = context.h;
  // As Box2D v3 does for contacts: no stiffer than a quarter of the substep rate, which
  // keeps the soft row well inside what the substep can resolve.
  const double hertz = std::min(context.settings.hertz, 0.25 / h);
  const double omega = 2.0 * 3.14159265358979323846 * hertz;
  const double zeta = context.settings.dampingRatio;
  const double a1 = 2.0 * zeta + h * omega, a2 = h * omega * a1, a3 = 1.0 / (1.0 + a2);
  const double biasRate = omega / a1;
  massScale_.resize(context.rows.size());
  impulseScale_.resize(context.rows.size());
  slack_.resize(context.rows.size());
  for (size_t i = 0; i < context.rows.size(); ++i) {
    Row<D>& row = context.rows[i];
    const bool slack = (row.kind == RowKind::AtMostZero && row.C < 0.0) || (row.kind == RowKind::AtLeastZero && row.C > 0.0);
    slack_[i] = slack;
    if (setsItsOwnTarget(row)) {  // their own target (RowTargets.h)
      massScale_[i] = 1.0;
      impulseScale_[i] = 0.0;
    } else if (slack) {  // speculative: close the gap within the substep, no more
      row.bias = row.C / h;
      massScale_[i] = 1.0;
      impulseScale_[i] = 0.0;
    } else {
      row.bias = biasRate * row.C;
      massScale_[i] = a2 * a3;
      impulseScale_[i] = a3;
    }
  }
}

template <int D>
template <bool UseBias>
void SoftStepSolver<D>::sweep(SolverContext<D>& context) {
  const std::span<Body<D>> bodies = context.bodies;
  const bool accumulate = context.settings.accumulate;
  for (size_t i = 0; i < context.rows.size(); ++i) {
    const Row<D>& row = context.rows[i];
    const double jv = jacobianTimesVelocity<D>(row, bodies);
    double delta;
    if constexpr (UseBias) {
      delta = -row.effectiveMass * massScale_[i] * rowVelocityError(row, jv) - impulseScale_[i] * row.lambda;
    } else if (slack_[i] || row.keepsBias) {
      // Relax keeps the targets that are not position corrections: a slack rope may not
      // pull its bodies past slack, a motor keeps its speed, a spring its force, a
      // bouncing contact its bounce.
      delta = -row.effectiveMass * rowVelocityError(row, jv);
    } else {
      delta = -row.effectiveMass * (jv - row.rate);  // rigid and unbiased (a moving target still moves)
    }
    updateRow(context, i, jv, delta, accumulate);
  }
}

template <int D>
void SoftStepSolver<D>::iterate(SolverContext<D>& context) {
  sweep<true>(context);
}

template <int D>
void SoftStepSolver<D>::relax(SolverContext<D>& context) {
  sweep<false>(context);
}

template class SoftStepSolver<2>;
template class SoftStepSolver<3>;

}  // namespace tether
