#pragma once
// The settings keyword arguments of tether.load, World.update_settings and
// tether.compare, read into the sandbox's SimulationOptions: the command line's run
// options with _ for - and Python types,
//   solver (str), dt (s), iterations, substeps, beta, warm_start (bool),
//   stabilisation (str), position_iterations, accumulate (bool), project_positions (bool), order (str), seed,
//   relaxation, hertz, damping_ratio, compliance (m/N), avbd_alpha, avbd_beta (N/m per m), avbd_gamma
// and, for how long a comparison runs, steps or time (s). None means "not given".
// The values are checked where the command line's are (overriddenSettings).

#include <string>

#include <pybind11/pybind11.h>

#include "sandbox/commands/SimulationOptions.h"

namespace tether::python {

// Sets the fields of options that settings gives. Throws pybind11::type_error for an
// unknown keyword or a value of the wrong type (naming the function and the keyword).
void readSettings(const pybind11::kwargs& settings, sandbox::SimulationOptions& options, bool withDuration,
                  const std::string& function);

// A CommandError's message with its command-line option named as the Python argument:
// "--damping-ratio: expected ..." -> "damping_ratio: expected ...".
std::string pythonMessage(const std::string& commandLineMessage);

}  // namespace tether::python
