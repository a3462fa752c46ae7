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
  std::vector<char> wanted(constraints.size(), filter.constraints.empty() ? 1 : 0);
  for (const std::string& name : filter.constraints) {
    bool found = false;
    for (size_t c = 0; c < constraints.size(); ++c) {
      if (constraints[c]->name() == name) wanted[c] = found = true;
    }
    if (!found) throw CommandError("--trace-constraints: the scene has no constraint named '" + name + "'", exitUsage);
  }
  for (size_t c = 0; c < constraints.size(); ++c) {
    for (int r = 0; r < constraints[c]->rowCount(); ++r) {
      constraintName_.push_back(constraints[c]->name());
      rowInConstraint_.push_back(r);
      selected_.push_back(wanted[c]);
      selectedRows_ += wanted[c];
    }
  }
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
