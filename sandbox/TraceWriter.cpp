#include "sandbox/TraceWriter.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "sandbox/CommandError.h"
#include "sandbox/NumberFormat.h"

namespace tether::sandbox {

namespace {

bool parseStep(std::string_view text, long& value) {
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size() && value >= 1;
}

// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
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

template <int D>
TraceWriter<D>::TraceWriter(std::ostream& out, const World<D>& world, const TraceFilter& filter)
    : out_(out), world_(world), filter_(filter) {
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
      constraintName_.push_back(csvField(constraints[c]->name()));
      rowInConstraint_.push_back(r);
      selected_.push_back(wanted[c]);
      selectedRows_ += wanted[c];
    }
  }
  out_ << "step,substep,iteration,constraint,row,C,jv_before,bias,effective_mass,delta_lambda,lambda,lower,upper,"
          "clamped,jv_after,phase,residual,exact_lambda\n";
}

template <int D>
void TraceWriter<D>::record(const TracePoint& where, const RowIterationRecord& r) {
  if (where.step < filter_.firstStep || (filter_.lastStep != -1 && where.step > filter_.lastStep)) return;
  // Rows past the constraints' are this step's contacts: named as they come, and kept
  // when no constraint filter is given.
  std::string contactName;
  int contactRow = 0;
  const bool isContact = size_t(r.row) >= selected_.size();
  if (isContact) {
    if (!filter_.constraints.empty()) return;
    contactName = csvField(world_.constraintOfRow(r.row, &contactRow).name());
  } else if (!selected_[size_t(r.row)]) {
    return;
  }
  out_ << where.step << ',' << where.substep << ',' << where.iteration << ','
       << (isContact ? contactName : constraintName_[size_t(r.row)]) << ','
       << (isContact ? contactRow : rowInConstraint_[size_t(r.row)]) << ',' << formatNumber(r.C) << ',' << formatNumber(r.jvBefore) << ','
       << formatNumber(r.bias) << ',' << formatNumber(r.effectiveMass) << ',' << formatNumber(r.deltaLambda) << ','
       << formatNumber(r.lambda) << ',' << formatNumber(r.lower) << ',' << formatNumber(r.upper) << ','
       << (r.clamped ? 1 : 0) << ',' << formatNumber(r.jvAfter) << ',' << where.phase << ','
       << formatNumber(std::abs(r.jvAfter + r.bias)) << ',' << formatNumber(r.exactLambda) << '\n';
  ++lines_;
}

template class TraceWriter<2>;
template class TraceWriter<3>;

}  // namespace tether::sandbox
