#include "sandbox/panels/SolverLab.h"

#include <algorithm>
#include <cmath>

namespace tether::sandbox {

template <int D>
void SolverLab::attach(World<D>& world) {
  records_.clear();
  iterationOfRecord_.clear();
  where_ = TracePoint{};
  nameRows_ = [this, &world] {
    constraintOfRow_.clear();
    rowInConstraint_.clear();
    names_.clear();
    auto add = [&](const Constraint<D>& constraint) {
      for (int r = 0; r < constraint.rowCount(); ++r) {
        constraintOfRow_.push_back(int(names_.size()));
        rowInConstraint_.push_back(r);
      }
      names_.push_back(constraint.name());
    };
    for (const auto& constraint : world.constraints()) add(*constraint);
    for (const auto& contact : world.contacts()) add(*contact);
    latestOfRow_.assign(constraintOfRow_.size(), -1);
  };
  nameRows_();
  world.setTraceSink(this);
}

void SolverLab::record(const TracePoint& where, const RowIterationRecord& row) {
  if (where.step != where_.step || where.substep != where_.substep) {
    records_.clear();
    iterationOfRecord_.clear();
    // Contacts come and go between steps: the rows are named again for each new step.
    if (where.step != where_.step) nameRows_();
    else std::fill(latestOfRow_.begin(), latestOfRow_.end(), -1);
  }
  where_ = where;
  latestOfRow_[size_t(row.row)] = int(records_.size());
  records_.push_back(row);
  iterationOfRecord_.push_back(where.iteration);
}

// Indexed, not searched: the panel's table asks for every row, and sorting asks again.
const RowIterationRecord* SolverLab::latest(int row) const {
  const int index = latestOfRow_[size_t(row)];
  return index < 0 ? nullptr : &records_[size_t(index)];
}

std::vector<float> SolverLab::residualByIteration() const {
  std::vector<float> residual(size_t(iterationsRecorded()), 0.0f);
  for (size_t i = 0; i < records_.size(); ++i) {
    const RowIterationRecord& r = records_[i];
    // The row's residual at the end of the iteration (TraceSink.h), as the trace's.
    float& value = residual[size_t(iterationOfRecord_[i] - 1)];
    value = std::max(value, float(r.residual));
  }
  return residual;
}

std::vector<float> SolverLab::lambdaByIteration(int row) const {
  std::vector<float> lambda;
  for (const RowIterationRecord& r : records_) {
    if (r.row == row) lambda.push_back(float(r.lambda));
  }
  return lambda;
}

std::vector<float> SolverLab::exactGapByIteration(int row) const {
  std::vector<float> gap;
  for (const RowIterationRecord& r : records_) {
    if (r.row == row && std::isfinite(r.exactLambda)) {
      gap.push_back(float(std::log10(std::max(std::abs(r.lambda - r.exactLambda), 1e-15))));
    }
  }
  return gap;
}

template void SolverLab::attach<2>(World<2>&);
template void SolverLab::attach<3>(World<3>&);

}  // namespace tether::sandbox
