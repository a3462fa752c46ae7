#include "physics/solvers/GaussSeidelSolver.h"

#include <algorithm>

namespace tether {

template <int D>
void GaussSeidelSolver<D>::iterate(SolverContext<D>& context) {
  const std::span<Body<D>> bodies = context.bodies;
  for (Row<D>& row : context.rows) {
    const double jv = jacobianTimesVelocity<D>(row, bodies);
    const double unclamped = row.lambda - row.effectiveMass * (jv + row.bias);
    const double clamped = std::clamp(unclamped, row.lower, row.upper);
    const double deltaLambda = clamped - row.lambda;
    row.lambda = clamped;
    applyImpulse(row, deltaLambda, bodies);
  }
}

template class GaussSeidelSolver<2>;
template class GaussSeidelSolver<3>;

}  // namespace tether
