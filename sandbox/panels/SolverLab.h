#pragma once
// What the solver panel shows: every row of the substep being solved, iteration by
// iteration, recorded through the trace sink. Works the same whether the world is
// stepped whole or one iteration at a time (World::advanceIteration).

#include <functional>
#include <string>
#include <vector>

#include "physics/world/World.h"

namespace tether::sandbox {

class SolverLab final : public TraceSink {
 public:
  // Names the rows after the world's constraints and attaches the lab as its sink. Rows
  // are named again at every new step, as contacts come and go.
  template <int D>
  void attach(World<D>& world);

  void record(const TracePoint& where, const RowIterationRecord& row) override;

  int rowCount() const { return int(constraintOfRow_.size()); }
  int constraintOfRow(int row) const { return constraintOfRow_[size_t(row)]; }
  int rowInConstraint(int row) const { return rowInConstraint_[size_t(row)]; }
  const std::string& constraintName(int row) const { return names_[size_t(constraintOfRow_[size_t(row)])]; }

  // Where the records of this substep were made (step, substep, the last iteration and
  // its phase); step 0 before the first record.
  const TracePoint& where() const { return where_; }
  // How many iterations of this substep have been recorded.
  int iterationsRecorded() const { return iterationOfRecord_.empty() ? 0 : iterationOfRecord_.back(); }
  // The last record of a row in this substep, or nullptr before its first iteration.
  const RowIterationRecord* latest(int row) const;

  // Per iteration of this substep: max over rows of |J v + b| as the sweep found it,
  // the work left for that iteration (0 once the rows agree).
  std::vector<float> residualByIteration() const;
  // Per iteration of this substep: the row's accumulated lambda after it.
  std::vector<float> lambdaByIteration(int row) const;
  // Per iteration: log10 |lambda - exact_lambda| of the row (how far from the direct answer).
  std::vector<float> exactGapByIteration(int row) const;

 private:
  // The world's rows as they are laid out now: the constraints', then this step's
  // contacts' (constraint index constraints().size() + k for contact k).
  std::function<void()> nameRows_;
  std::vector<int> constraintOfRow_, rowInConstraint_;
  std::vector<std::string> names_;
  std::vector<RowIterationRecord> records_;  // this substep, in the order they came
  std::vector<int> iterationOfRecord_;       // from 1
  std::vector<int> latestOfRow_;             // per row: its last record in records_, or -1
  TracePoint where_{};
};

}  // namespace tether::sandbox
