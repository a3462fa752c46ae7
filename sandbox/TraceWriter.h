#pragma once
// The solver trace as CSV (`run --trace FILE.csv`): one line per row per solver
// iteration, columns
//   step,substep,iteration,constraint,row,C,jv_before,bias,effective_mass,delta_lambda,
//   lambda,lower,upper,clamped,jv_after,phase,residual,exact_lambda
// where row counts from 0 within its constraint and residual = |jv_after + bias|, the
// amount by which the row's velocity equation J v + b = 0 is still unmet (for a clamped
// row it is not meant to be met), and exact_lambda is the direct solution of the same
// rows at the start of the solve (what the iterations are heading for). Filters keep big runs small: a range of steps and a
// set of constraint names.

#include <optional>
#include <ostream>
#include <string>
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

template <int D>
class TraceWriter final : public TraceSink {
 public:
  // Throws CommandError for a constraint name the world does not have.
  TraceWriter(std::ostream& out, const World<D>& world, const TraceFilter& filter);
  void record(const TracePoint& where, const RowIterationRecord& row) override;
  long lines() const { return lines_; }
  // Rows the filter lets through, per iteration.
  long rowsPerIteration() const { return selectedRows_; }

 private:
  std::ostream& out_;
  const World<D>& world_;
  TraceFilter filter_;
  std::vector<std::string> constraintName_;  // per row of World::rows()
  std::vector<int> rowInConstraint_;
  std::vector<char> selected_;
  long selectedRows_ = 0;
  long lines_ = 0;
};

}  // namespace tether::sandbox
