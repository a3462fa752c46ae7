#pragma once
// The solver trace as CSV (`run --trace FILE.csv`): a header row with the columns of
// TraceLines.h, then one line per row per solver iteration. Numbers are written as the
// shortest text that reads back as the same double.

#include <ostream>

#include "sandbox/output/TraceLines.h"

namespace tether::sandbox {

template <int D>
class TraceWriter final : public TraceLineSink<D> {
 public:
  // Writes the header. Throws CommandError for a constraint name the world does not have.
  TraceWriter(std::ostream& out, const World<D>& world, const TraceFilter& filter);

 private:
  void writeLine(const TraceLine& line) override;
  std::ostream& out_;
};

}  // namespace tether::sandbox
