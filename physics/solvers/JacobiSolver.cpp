#include "physics/solvers/JacobiSolver.h"

#include "physics/solvers/RowUpdate.h"

namespace tether {

template <int D>
void JacobiSolver<D>::iterate(SolverContext<D>& context) {
  const std::span<Body<D>> bodies = context.bodies;
  const double omega = context.settings.relaxation;
  const bool accumulate = context.settings.accumulate;
  jv_.resize(context.rows.size());
  for (size_t i = 0; i < context.rows.size(); ++i) jv_[i] = jacobianTimesVelocity<D>(context.rows[i], bodies);
  for (size_t i = 0; i < context.rows.size(); ++i) {
    const Row<D>& row = context.rows[i];
    const double increment = -(omega * row.effectiveMass * rowVelocityError(row, jv_[i]));
    // J v after: this row's own change only; the others arrive in the same iteration.
    updateRow(context, i, jv_[i], increment, accumulate, JvAfter::OwnChangeOnly);
  }
}

template class JacobiSolver<2>;
template class JacobiSolver<3>;

}  // namespace tether
