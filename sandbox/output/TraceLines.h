#pragma once
// The solver trace as lines: one line per row per solver iteration, with the columns
//   step,substep,iteration,constraint,row,C,jv_before,bias,effective_mass,delta_lambda,
//   lambda,lower,upper,clamped,jv_after,phase,residual,exact_lambda,penalty,force,body_update
// (and, when a breakable constraint breaks, a line per row of it with phase "break",
// TraceLineSink::constraintBroke) where row counts from 0 within its constraint and
// residual = |J v + b + gamma lambda| of the row at the end of the iteration, after the
// whole sweep: the amount by which the row's velocity equation is still unmet (0 for a
// row the clamp holds at a bound it is pushed against), which falls as the solver
// converges, and exact_lambda is the direct solution of the same rows at the start of
// the solve (what the iterations are heading for). penalty, force and body_update are
// AVBD's (the row's penalty k, its force f and the larger |dq| of its two bodies' block
// solves in the iteration; TraceSink.h), nan under the other solvers.
//
// The columns have one home, forEachTraceField: the CSV file (TraceWriter) and the
// Python module's arrays both read a line through it. Filters keep big runs small: a
// range of steps and a set of constraint names.

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "physics/world/World.h"

namespace tether::sandbox {

struct TraceFilter {
  long firstStep = 1;
  long lastStep = -1;  // -1: no end
  std::vector<std::string> constraints;  // empty: all
};

// "A:B", "A:" or "A" (steps count from 1). Throws CommandError.
TraceFilter parseTraceSteps(const std::string& text);
// "rod1,rod2". Throws CommandError (naming the option) for an empty name.
std::vector<std::string> parseNameList(const std::string& text, const std::string& option = "--trace-constraints");

// One line of the trace: where in the step, which row (its constraint's name and its
// index within that constraint), and what the row did in that iteration.
struct TraceLine {
  const TracePoint& where;
  const std::string& constraint;
  int rowInConstraint;
  const RowIterationRecord& record;
};

// Calls field(name, value) for each column of the line, in the order above. Values are
// long (step), int (substep, iteration, row), std::string_view (constraint, phase),
// double and bool (clamped).
template <typename Field>
void forEachTraceField(const TraceLine& line, Field&& field) {
  const RowIterationRecord& r = line.record;
  field("step", line.where.step);
  field("substep", line.where.substep);
  field("iteration", line.where.iteration);
  field("constraint", std::string_view(line.constraint));
  field("row", line.rowInConstraint);
  field("C", r.C);
  field("jv_before", r.jvBefore);
  field("bias", r.bias);
  field("effective_mass", r.effectiveMass);
  field("delta_lambda", r.deltaLambda);
  field("lambda", r.lambda);
  field("lower", r.lower);
  field("upper", r.upper);
  field("clamped", r.clamped);
  field("jv_after", r.jvAfter);
  field("phase", std::string_view(line.where.phase));
  field("residual", r.residual);
  field("exact_lambda", r.exactLambda);
  field("penalty", r.penalty);
  field("force", r.force);
  field("body_update", r.bodyUpdate);
}

// The column names, in order.
std::vector<std::string> traceColumns();

// A trace sink that turns the world's records into lines: those the filter lets
// through, each row named after its constraint (a step's contacts as they come).
template <int D>
class TraceLineSink : public TraceSink {
 public:
  // Throws CommandError for a constraint name the world does not have.
  TraceLineSink(const World<D>& world, const TraceFilter& filter);
  void record(const TracePoint& where, const RowIterationRecord& row) final;
  void constraintBroke(const TracePoint& where, int constraintIndex) final;
  long lines() const { return lines_; }
  // Rows the filter lets through, per iteration.
  long rowsPerIteration() const { return selectedRows_; }

 protected:
  virtual void writeLine(const TraceLine& line) = 0;

 private:
  void nameRows();

  const World<D>& world_;
  TraceFilter filter_;
  std::vector<char> wanted_;  // per constraint: let through by the filter
  std::vector<std::string> constraintName_;  // per row of World::rows()
  std::vector<int> rowInConstraint_;
  std::vector<char> selected_;
  long selectedRows_ = 0;
  long lines_ = 0;
};

extern template class TraceLineSink<2>;
extern template class TraceLineSink<3>;

}  // namespace tether::sandbox
