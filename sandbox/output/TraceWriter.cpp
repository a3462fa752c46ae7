#include "sandbox/output/TraceWriter.h"

#include <type_traits>

#include "sandbox/output/NumberFormat.h"

namespace tether::sandbox {

namespace {

// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string csvField(std::string_view text) {
  if (text.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(text);
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

template <int D>
TraceWriter<D>::TraceWriter(std::ostream& out, const World<D>& world, const TraceFilter& filter)
    : TraceLineSink<D>(world, filter), out_(out) {
  const char* separator = "";
  for (const std::string& column : traceColumns()) {
    out_ << separator << column;
    separator = ",";
  }
  out_ << '\n';
}

template <int D>
void TraceWriter<D>::writeLine(const TraceLine& line) {
  const char* separator = "";
  forEachTraceField(line, [&](std::string_view, const auto& value) {
    using T = std::decay_t<decltype(value)>;
    out_ << separator;
    separator = ",";
    if constexpr (std::is_same_v<T, double>) {
      out_ << formatNumber(value);
    } else if constexpr (std::is_same_v<T, bool>) {
      out_ << (value ? 1 : 0);
    } else if constexpr (std::is_same_v<T, std::string_view>) {
      out_ << csvField(value);
    } else {
      out_ << value;
    }
  });
  out_ << '\n';
}

template class TraceWriter<2>;
template class TraceWriter<3>;

}  // namespace tether::sandbox
