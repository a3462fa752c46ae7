#include "sandbox/SolverLab.h"

#include <algorithm>
#include <cmath>

namespace tether::sandbox {

template <int D>
void SolverLab::attach(World<D>& world) {
  constraintOfRow_.clear();
  rowInConstraint_.clear();
  names_.clear();
  records_.clear();
  iterationOfRecord_.clear();
  where_ = TracePoint{};
  const auto& constraints = world.constraints();
  for (size_t c = 0; c < constraints.size(); ++c) {
    names_.push_back(constraints[c]->name());
    for (int r = 0; r < constraints[c]->rowCount(); ++r) {
      constraintOfRow_.push_back(int(c));
      rowInConstraint_.push_back(r);
    }
  }
  latestOfRow_.assign(constraintOfRow_.size(), -1);
  world.setTraceSink(this);
}

void SolverLab::record(const TracePoint& where, const RowIterationRecord& row) {
  if (where.step != where_.step || where.substep != where_.substep) {
    records_.clear();
    iterationOfRecord_.clear();
    std::fill(latestOfRow_.begin(), latestOfRow_.end(), -1);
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
    float& value = residual[size_t(iterationOfRecord_[i] - 1)];
    value = std::max(value, float(std::abs(r.jvBefore + r.bias)));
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
