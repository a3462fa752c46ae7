#include "sandbox/output/TraceLines.h"

#include <charconv>
#include <sstream>

#include "sandbox/commands/CommandError.h"

namespace tether::sandbox {

namespace {

bool parseStep(std::string_view text, long& value) {
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size() && value >= 1;
}

}  // namespace

TraceFilter parseTraceSteps(const std::string& text) {
  TraceFilter filter;
  const size_t colon = text.find(':');
  const std::string_view first = std::string_view(text).substr(0, colon);
  const bool ok = colon == std::string::npos
      ? parseStep(first, filter.firstStep) && parseStep(first, filter.lastStep)
      : parseStep(first, filter.firstStep) &&
            (colon + 1 == text.size() || parseStep(std::string_view(text).substr(colon + 1), filter.lastStep));
  if (!ok || (filter.lastStep != -1 && filter.lastStep < filter.firstStep)) {
    throw CommandError("--trace-steps: expected A:B, A: or A with steps counted from 1 (A <= B), got '" + text + "'",
                       exitUsage);
  }
  return filter;
}

std::vector<std::string> parseNameList(const std::string& text, const std::string& option) {
  std::vector<std::string> names;
  std::stringstream in(text);
  std::string name;
  while (std::getline(in, name, ',')) {
    if (name.empty()) throw CommandError(option + ": expected names separated by commas, got '" + text + "'", exitUsage);
    names.push_back(name);
  }
  if (names.empty()) throw CommandError(option + ": expected at least one name", exitUsage);
  return names;
}

std::vector<std::string> traceColumns() {
  const TracePoint where;
  const std::string constraint;
  const RowIterationRecord record;
  std::vector<std::string> names;
  forEachTraceField(TraceLine{where, constraint, 0, record},
                    [&](std::string_view name, const auto&) { names.emplace_back(name); });
  return names;
}

template <int D>
TraceLineSink<D>::TraceLineSink(const World<D>& world, const TraceFilter& filter) : world_(world), filter_(filter) {
  const auto& constraints = world.constraints();
  wanted_.assign(constraints.size(), filter.constraints.empty() ? 1 : 0);
  for (const std::string& name : filter.constraints) {
    bool found = false;
    for (size_t c = 0; c < constraints.size(); ++c) {
      if (constraints[c]->name() == name) wanted_[c] = found = true;
    }
    if (!found) throw CommandError("--trace-constraints: the scene has no constraint named '" + name + "'", exitUsage);
  }
  nameRows();
}

// Each row of World::rows() named after its constraint, as the rows are laid out: a
// broken constraint has none (BreakLimit.h).
template <int D>
void TraceLineSink<D>::nameRows() {
  const auto& constraints = world_.constraints();
  constraintName_.clear();
  rowInConstraint_.clear();
  selected_.clear();
  selectedRows_ = 0;
  for (size_t c = 0; c < constraints.size(); ++c) {
    for (int r = 0; r < constraints[c]->rowsInSolve(); ++r) {
      constraintName_.push_back(constraints[c]->name());
      rowInConstraint_.push_back(r);
      selected_.push_back(wanted_[c]);
      selectedRows_ += wanted_[c];
    }
  }
}

// A break is one line per row of the constraint, phase "break", iteration 0, after the
// step's last iteration: lambda is the row's impulse over the whole step (the sum over
// its substeps), lower and upper the impulse the limit allows in a step (-limit dt,
// limit dt; the force limit on force rows, the torque limit on torque rows), clamped
// true. Then the rows are named again, without the broken constraint's.
template <int D>
void TraceLineSink<D>::constraintBroke(const TracePoint& where, int constraintIndex) {
  const Constraint<D>& constraint = *world_.constraints()[size_t(constraintIndex)];
  const bool inSteps = where.step >= filter_.firstStep && (filter_.lastStep == -1 || where.step <= filter_.lastStep);
  if (inSteps && wanted_[size_t(constraintIndex)]) {
    const double dt = world_.settings().dt;
    for (int r = 0; r < constraint.rowCount(); ++r) {
      const int index = world_.rowOffset(constraintIndex) + r;
      const Row<D>& row = world_.rows()[size_t(index)];
      const double limit = isTorqueRow(row) ? constraint.breakLimit().torque : constraint.breakLimit().force;
      RowIterationRecord record;
      record.row = index;
      record.C = row.C;
      record.bias = row.bias;
      record.effectiveMass = row.effectiveMass;
      record.lambda = constraint.lastStepImpulse()[size_t(r)];
      record.lower = -limit * dt;
      record.upper = limit * dt;
      record.clamped = true;
      record.jvAfter = -row.bias;  // no residual: the row is gone
      record.residual = 0.0;
      writeLine(TraceLine{where, constraint.name(), r, record});
      ++lines_;
    }
  }
  nameRows();
}

template <int D>
void TraceLineSink<D>::record(const TracePoint& where, const RowIterationRecord& r) {
  if (where.step < filter_.firstStep || (filter_.lastStep != -1 && where.step > filter_.lastStep)) return;
  // Rows past the constraints' are this step's contacts: named as they come, and kept
  // when no constraint filter is given.
  if (size_t(r.row) >= selected_.size()) {
    if (!filter_.constraints.empty()) return;
    int contactRow = 0;
    const std::string& contactName = world_.constraintOfRow(r.row, &contactRow).name();
    writeLine(TraceLine{where, contactName, contactRow, r});
  } else {
    if (!selected_[size_t(r.row)]) return;
    writeLine(TraceLine{where, constraintName_[size_t(r.row)], rowInConstraint_[size_t(r.row)], r});
  }
  ++lines_;
}

template class TraceLineSink<2>;
template class TraceLineSink<3>;

}  // namespace tether::sandbox
