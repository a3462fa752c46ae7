#pragma once
// The trace of one solver iteration, held until the iteration ends: a solver reports a
// row as it updates it, but the row's residual |J v + b + gamma lambda| that shows
// convergence is the one left after the whole sweep (the rows after it have moved the
// velocities again). The World lets the solver report here, then fills in every
// record's residual from the rows and bodies as the iteration left them and passes the
// records on to the caller's sink, in the order the solver made them.

#include <span>
#include <string_view>
#include <vector>

#include "physics/body/Body.h"
#include "physics/constraints/Row.h"
#include "physics/solvers/TraceSink.h"

namespace tether {

class IterationTrace final : public TraceSink {
 public:
  void record(const TracePoint& where, const RowIterationRecord& row) override {
    where_ = where;
    records_.push_back(row);
  }

  // After the iteration: each record's residual (Row.h's rowResidual; in a relax
  // iteration, of the relax equation, J v - rate without the bias), then the sink.
  template <int D>
  void forward(std::span<const Row<D>> rows, std::span<const Body<D>> bodies, TraceSink& sink) {
    const bool relax = std::string_view(where_.phase) == "relax";
    for (RowIterationRecord& record : records_) {
      record.residual = rowResidual(rows[size_t(record.row)], bodies, relax);
      sink.record(where_, record);
    }
    records_.clear();
  }

 private:
  TracePoint where_{};
  std::vector<RowIterationRecord> records_;
};

}  // namespace tether
