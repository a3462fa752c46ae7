#include "physics/solvers/GaussSeidelSolver.h"

#include <algorithm>

#include "physics/solvers/RowUpdate.h"

namespace tether {

namespace {

// One sweep over the rows in the given order (empty: forward), each solved against the
// velocities the rows before it left: delta lambda = -effectiveMass (J v + b + gamma lambda).
template <int D>
void sweep(SolverContext<D>& context, const std::vector<int>& order) {
  const size_t count = context.rows.size();
  const bool accumulate = context.settings.accumulate;
  for (size_t k = 0; k < count; ++k) {
    const size_t i = order.empty() ? k : size_t(order[k]);
    const Row<D>& row = context.rows[i];
    const double jv = jacobianTimesVelocity<D>(row, context.bodies);
    updateRow(context, i, jv, -(row.effectiveMass * rowVelocityError(row, jv)), accumulate);
  }
}

// The same sweep over the compact rows and velocities (HotRow.h), in sweep order. Each
// row's new lambda also goes to its Row as it is made: those stores overlap the
// arithmetic, where a pass of their own after the sweep would wait for memory.
template <bool Accumulate, int D>
void sweepHot(std::span<HotRow<D>> hot, std::span<BodyVelocity<D>> velocities, std::span<Row<D>> rows,
              std::span<const int> order) {
  for (size_t k = 0; k < hot.size(); ++k) {
    const HotRow<D>& row = hot[k];
    const double jv = jacobianTimesVelocity(row, velocities[size_t(row.bodyA)], velocities[size_t(row.bodyB)]);
    clampAndApply(hot, k, -(row.effectiveMass * rowVelocityError(row, jv)), Accumulate, velocities);
    writeBackHotRow(row, rows[order.empty() ? k : size_t(order[k])]);
  }
}

}  // namespace

template <int D>
void GaussSeidelSolver<D>::prepare(SolverContext<D>& context) {
  Solver<D>::prepare(context);
  sweepsCompactCopy_ = context.settings.order == RowOrder::Colour;
  hotIsCurrent_ = false;  // new rows: gathered again at the first iteration
  order_.update(context.settings, context.rows.size(), context.bodies, [&](std::vector<int>& pattern) {
    RowColouring<D>::patternOf(context.rows, pattern);
  });
}

template <int D>
void GaussSeidelSolver<D>::saveState(std::vector<double>& out) const {
  order_.saveState(out);
}

template <int D>
void GaussSeidelSolver<D>::restoreState(std::span<const double> in) {
  order_.restoreState(in, "gauss-seidel");
}

// The compact copy of the rows and velocities (HotRow.h), from the Rows and Bodies as
// they are (after the warm start, which Solver::warmStart applied to the Bodies).
template <int D>
void GaussSeidelSolver<D>::gatherHot(SolverContext<D>& context) {
  const size_t count = context.rows.size();
  gatherVelocities<D>(context.bodies, velocities_);
  placeRows(order_.order(), count, positionOf_);
  hotRows_.resize(count);
  for (size_t i = 0; i < count; ++i) gatherHotRow<D>(context.rows, i, positionOf_, hotRows_);
  hotRowsFrom_ = context.rows.data();
  velocitiesFrom_ = context.bodies.data();
  hotIsCurrent_ = true;
}

template <int D>
void GaussSeidelSolver<D>::iterate(SolverContext<D>& context) {
  if (context.trace || !sweepsCompactCopy_) {  // row by row on the Rows themselves
    sweep(context, order_.order());
    hotIsCurrent_ = false;  // the Rows and Bodies moved on without the compact copy
    return;
  }
  if (!hotIsCurrent_ || hotRowsFrom_ != context.rows.data() || hotRows_.size() != context.rows.size() ||
      velocitiesFrom_ != context.bodies.data() || velocities_.size() != context.bodies.size()) {
    gatherHot(context);
  }
  if (context.settings.accumulate) sweepHot<true, D>(hotRows_, velocities_, context.rows, order_.order());
  else sweepHot<false, D>(hotRows_, velocities_, context.rows, order_.order());
  writeBackVelocities<D>(velocities_, context.bodies);
}

template <int D>
void PositionProjectionSolver<D>::prepare(SolverContext<D>& context) {
  GaussSeidelSolver<D>::prepare(context);
  // No Baumgarte bias: only a slack limit keeps its speculative C / h.
  for (Row<D>& row : context.rows) row.bias = baumgarteBias(row.kind, row.C, 0.0, 0.0, context.h);
}

template class GaussSeidelSolver<2>;
template class GaussSeidelSolver<3>;
template class PositionProjectionSolver<2>;
template class PositionProjectionSolver<3>;

}  // namespace tether
