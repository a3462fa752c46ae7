#pragma once
// One row's record for the trace sink, in one place for every solver.

#include "physics/solvers/Solver.h"

namespace tether {

template <int D>
RowIterationRecord rowRecord(const SolverContext<D>& context, int index, const Row<D>& row, double jvBefore,
                             double deltaLambda, bool clamped, double jvAfter) {
  RowIterationRecord record;
  record.row = index;
  record.C = row.C;
  record.jvBefore = jvBefore;
  record.bias = row.bias;
  record.effectiveMass = row.effectiveMass;
  record.deltaLambda = deltaLambda;
  record.lambda = row.lambda;
  record.lower = row.lower;
  record.upper = row.upper;
  record.clamped = clamped;
  record.jvAfter = jvAfter;
  if (size_t(index) < context.exactLambda.size()) record.exactLambda = context.exactLambda[size_t(index)];
  return record;
}

template <int D>
void reportRow(const SolverContext<D>& context, int index, const Row<D>& row, double jvBefore, double deltaLambda,
               bool clamped, double jvAfter) {
  context.trace->record(context.where, rowRecord(context, index, row, jvBefore, deltaLambda, clamped, jvAfter));
}

}  // namespace tether
