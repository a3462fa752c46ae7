#pragma once
// The per-step metrics file (--metrics): one CSV line per step, starting with step 0
// (the state the scene file gives), columns
//   step,time,max_error,rms_error,kinetic_energy,potential_energy,energy
// where the errors are over constraints (|C|, the norm over a constraint's rows).

#include <ostream>

#include "physics/world/World.h"

namespace tether::sandbox {

void writeMetricsHeader(std::ostream& out);

// Throws CommandError (status 3) when a value is not finite: the simulation diverged.
template <int D>
void writeMetricsLine(std::ostream& out, const World<D>& world);

}  // namespace tether::sandbox
