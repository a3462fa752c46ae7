#include "python/LoadOptions.h"

#include <functional>
#include <map>

namespace py = pybind11;

namespace tether::python {

namespace {

using sandbox::SimulationOptions;

// Python's own wording for a wrong type: "iterations: expected an int, got float (2.5)".
[[noreturn]] void wrongType(const std::string& function, const std::string& name, const char* expected,
                            const py::handle& value) {
  throw py::type_error(function + "(): " + name + ": expected " + expected + ", got " +
                       std::string(py::str(py::type::of(value).attr("__name__"))) + " (" +
                       std::string(py::repr(value)) + ")");
}

// An int that is not a bool (True is an int in Python, but never a count).
long wholeNumber(const std::string& function, const std::string& name, const py::handle& value) {
  if (!py::isinstance<py::int_>(value) || py::isinstance<py::bool_>(value)) wrongType(function, name, "an int", value);
  return value.cast<long>();
}

double number(const std::string& function, const std::string& name, const py::handle& value) {
  if (py::isinstance<py::bool_>(value) || !(py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value))) {
    wrongType(function, name, "a number", value);
  }
  return value.cast<double>();
}

std::string text(const std::string& function, const std::string& name, const py::handle& value) {
  if (!py::isinstance<py::str>(value)) wrongType(function, name, "a str", value);
  return value.cast<std::string>();
}

bool flag(const std::string& function, const std::string& name, const py::handle& value) {
  if (!py::isinstance<py::bool_>(value)) wrongType(function, name, "True or False", value);
  return value.cast<bool>();
}

using Reader = std::function<void(const std::string& function, const py::handle& value, SimulationOptions& o)>;

// Each keyword, and how it reads into the options.
const std::map<std::string, Reader>& settingReaders() {
  static const std::map<std::string, Reader> readers = {
      {"solver", [](auto& f, auto& v, auto& o) { o.solver = text(f, "solver", v); }},
      {"dt", [](auto& f, auto& v, auto& o) { o.dt = number(f, "dt", v); }},
      {"iterations", [](auto& f, auto& v, auto& o) { o.iterations = int(wholeNumber(f, "iterations", v)); }},
      {"substeps", [](auto& f, auto& v, auto& o) { o.substeps = int(wholeNumber(f, "substeps", v)); }},
      {"beta", [](auto& f, auto& v, auto& o) { o.beta = number(f, "beta", v); }},
      {"warm_start", [](auto& f, auto& v, auto& o) { o.warmStart = flag(f, "warm_start", v); }},
      {"stabilisation", [](auto& f, auto& v, auto& o) { o.stabilisation = text(f, "stabilisation", v); }},
      {"position_iterations",
       [](auto& f, auto& v, auto& o) { o.positionIterations = int(wholeNumber(f, "position_iterations", v)); }},
      {"accumulate", [](auto& f, auto& v, auto& o) { o.accumulate = flag(f, "accumulate", v); }},
      {"project_positions", [](auto& f, auto& v, auto& o) { o.projectPositions = flag(f, "project_positions", v); }},
      {"order", [](auto& f, auto& v, auto& o) { o.order = text(f, "order", v); }},
      {"seed",
       [](auto& f, auto& v, auto& o) {
         const long seed = wholeNumber(f, "seed", v);
         if (seed < 0 || seed > long(0xffffffffL)) throw py::value_error("seed: expected a whole number from 0 to 2**32 - 1");
         o.seed = unsigned(seed);
       }},
      {"relaxation", [](auto& f, auto& v, auto& o) { o.relaxation = number(f, "relaxation", v); }},
      {"hertz", [](auto& f, auto& v, auto& o) { o.hertz = number(f, "hertz", v); }},
      {"damping_ratio", [](auto& f, auto& v, auto& o) { o.dampingRatio = number(f, "damping_ratio", v); }},
      {"compliance", [](auto& f, auto& v, auto& o) { o.compliance = number(f, "compliance", v); }},
      {"avbd_alpha", [](auto& f, auto& v, auto& o) { o.avbdAlpha = number(f, "avbd_alpha", v); }},
      {"avbd_beta", [](auto& f, auto& v, auto& o) { o.avbdBeta = number(f, "avbd_beta", v); }},
      {"avbd_gamma", [](auto& f, auto& v, auto& o) { o.avbdGamma = number(f, "avbd_gamma", v); }},
  };
  return readers;
}

}  // namespace

void readSettings(const py::kwargs& settings, SimulationOptions& options, bool withDuration,
                  const std::string& function) {
  const auto& readers = settingReaders();
  for (const auto& [key, value] : settings) {
    const std::string name = key.cast<std::string>();
    if (value.is_none()) continue;
    if (withDuration && name == "steps") {
      options.steps = wholeNumber(function, name, value);
      options.time.reset();
    } else if (withDuration && name == "time") {
      options.time = number(function, name, value);
      options.steps.reset();
    } else if (const auto reader = readers.find(name); reader != readers.end()) {
      reader->second(function, value, options);
    } else {
      std::string known;
      for (const auto& [keyword, unused] : readers) known += (known.empty() ? "" : ", ") + keyword;
      if (withDuration) known += ", steps, time";
      throw py::type_error(function + "() got an unexpected keyword argument '" + name + "' (settings: " + known + ")");
    }
  }
  sandbox::checkSimulationOptions(options);  // the command line's checks, with its messages
}

std::string pythonMessage(const std::string& message) {
  // Options whose Python name is not the flag's.
  static const std::map<std::string, std::string> renamed = {{"--trace-constraints", "constraints"},
                                                             {"--compare", "solvers"}};
  if (message.rfind("--", 0) != 0) return message;
  const size_t colon = message.find(':');
  if (colon == std::string::npos) return message;
  const std::string flag = message.substr(0, colon);
  std::string name;
  if (const auto found = renamed.find(flag); found != renamed.end()) {
    name = found->second;
  } else {
    name = flag.substr(2);
    for (char& c : name) c = c == '-' ? '_' : c;
  }
  return name + message.substr(colon);
}

}  // namespace tether::python
