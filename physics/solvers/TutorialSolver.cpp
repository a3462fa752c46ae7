#include "physics/solvers/TutorialSolver.h"

#include <algorithm>

#include "physics/solvers/RowReport.h"

namespace tether {

template <int D>
void TutorialSolver<D>::prepare(SolverContext<D>& context) {
  const double constraintDt = context.h / double(std::max(context.settings.iterations, 1));
  for (Row<D>& row : context.rows) {
    // bias = -(0.01 / constraintDt) * offset with offset = -C. A slack rope is left alone.
    const bool slack = row.kind == RowKind::AtMostZero && row.C < 0.0;
    row.bias = slack ? row.C / context.h : biasFactor / constraintDt * row.C;
  }
}

// The course's loop as written (linear parts of J only, the increment clamped, then the
// sum): it keeps its own loop instead of the row update the other solvers share
// (RowUpdate.h), so that it reads line for line like the tutorial.
template <int D>
void TutorialSolver<D>::iterate(SolverContext<D>& context) {
  const std::span<Body<D>> bodies = context.bodies;
  for (size_t i = 0; i < context.rows.size(); ++i) {
    Row<D>& row = context.rows[i];
    Body<D>& a = bodies[size_t(row.bodyA)];
    Body<D>& b = bodies[size_t(row.bodyB)];
    // Linear parts of J only, as the tutorial's rod has no angular terms.
    const double jv = row.linearA.dot(a.linearVelocity) + row.linearB.dot(b.linearVelocity);
    const double constraintMass =
        a.inverseMass * row.linearA.squaredNorm() + b.inverseMass * row.linearB.squaredNorm();
    if (constraintMass == 0.0) continue;
    const double unclamped = -(jv + row.bias + row.softness * row.lambda) / (constraintMass + row.softness);
    double lambda = std::clamp(unclamped, row.lower, row.upper);  // per iteration
    // and for the sum of the iterations (only a two-sided bound can act here)
    if (row.lambda + lambda > row.upper) lambda = row.upper - row.lambda;
    if (row.lambda + lambda < row.lower) lambda = row.lower - row.lambda;
    a.linearVelocity += a.inverseMass * lambda * row.linearA;
    b.linearVelocity += b.inverseMass * lambda * row.linearB;
    row.lambda += lambda;
    if (context.trace) {
      const double jvAfter = row.linearA.dot(a.linearVelocity) + row.linearB.dot(b.linearVelocity);
      reportRow(context, int(i), row, jv, lambda, lambda != unclamped, jvAfter);
    }
  }
}

template class TutorialSolver<2>;
template class TutorialSolver<3>;

}  // namespace tether
