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
  for (size_t i = 0; i < context.rows.size(); ++i) {
    Row<D>& row = context.rows[i];
    if (setsItsOwnTarget(row)) {  // their own target (RowTargets.h)
      massScale_[i] = 1.0;
      impulseScale_[i] = 0.0;
    } else if (isSlack(row)) {  // speculative: close the gap within the substep, no more
      row.bias = row.C / h;
      massScale_[i] = 1.0;
      impulseScale_[i] = 0.0;
    } else {
      row.bias = biasRate * row.C;
      massScale_[i] = a2 * a3;
      impulseScale_[i] = a3;
    }
  }
  blocks_.build(context.rows, context.constraints);
  const std::span<const RowBlock> blocks = blocks_.blocks();
  order_.update(context.settings, blocks.size(), context.bodies, [&](std::vector<int>& pattern) {
    pattern.resize(2 * blocks.size());  // a block's rows join the same two bodies
    for (size_t k = 0; k < blocks.size(); ++k) {
      pattern[2 * k] = context.rows[size_t(blocks[k].first)].bodyA;
      pattern[2 * k + 1] = context.rows[size_t(blocks[k].first)].bodyB;
    }
  });
}

template <int D>
template <bool UseBias>
void SoftStepSolver<D>::sweep(SolverContext<D>& context) {
  const bool accumulate = context.settings.accumulate;
  const std::span<const RowBlock> blocks = blocks_.blocks();
  for (size_t k = 0; k < blocks.size(); ++k) {
    const RowBlock& block = blocks[order_.unitAt(k)];
    if (block.count == 1) {
      solveRow<UseBias>(context, size_t(block.first), accumulate);
    } else {
      solveBlock<UseBias>(context, block, accumulate);
    }
  }
}

template <int D>
template <bool UseBias>
void SoftStepSolver<D>::solveRow(SolverContext<D>& context, size_t i, bool accumulate) {
  const Row<D>& row = context.rows[i];
  const double jv = jacobianTimesVelocity<D>(row, context.bodies);
  double delta;
  if constexpr (UseBias) {
    delta = -row.effectiveMass * massScale_[i] * rowVelocityError(row, jv) - impulseScale_[i] * row.lambda;
  } else {
    delta = -row.effectiveMass * relaxVelocityError(row, jv);  // rigid, without the position correction
  }
  updateRow(context, i, jv, delta, accumulate);
}

// A joint's rows at once: r = J v + b (relax: J v - rate), x = K^-1 r, and each row's
// delta lambda_k = -mass scale x_k - impulse scale lambda_k (relax: -x_k).
template <int D>
template <bool UseBias>
void SoftStepSolver<D>::solveBlock(SolverContext<D>& context, const RowBlock& block, bool accumulate) {
  constexpr int maxRows = RowBlocks<D>::maxRows;
  const std::span<const Body<D>> bodies = context.bodies;
  const int n = block.count;
  const double* inverse = blocks_.inverse(block);
  double jv[maxRows], error[maxRows];
  for (int k = 0; k < n; ++k) {
    const Row<D>& row = context.rows[size_t(block.first + k)];
    jv[k] = jacobianTimesVelocity<D>(row, bodies);
    error[k] = UseBias ? jv[k] + row.bias : relaxVelocityError(row, jv[k]);
  }
  ClampedLambda next[maxRows];
  for (int k = 0; k < n; ++k) {
    const size_t i = size_t(block.first + k);
    double x = 0.0;
    for (int l = 0; l < n; ++l) x += inverse[k * n + l] * error[l];
    const double delta = UseBias ? -massScale_[i] * x - impulseScale_[i] * context.rows[i].lambda : -x;
    next[k] = clampAndApply(context.rows, i, delta, accumulate, context.bodies);
  }
  if (context.trace) {
    for (int k = 0; k < n; ++k) {
      const Row<D>& row = context.rows[size_t(block.first + k)];
      reportRow(context, block.first + k, row, jv[k], next[k].applied, next[k].clamped, jacobianTimesVelocity<D>(row, bodies));
    }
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

template <int D>
void SoftStepSolver<D>::saveState(std::vector<double>& out) const {
  if (order_.seeded()) order_.saveState(out);
}

template <int D>
void SoftStepSolver<D>::restoreState(std::span<const double> in) {
  if (in.empty()) order_.forgetShuffle();  // saved before the shuffled order drew
  else order_.restoreState(in, "soft-step");
}

template class SoftStepSolver<2>;
template class SoftStepSolver<3>;

}  // namespace tether
