#include "sandbox/output/MetricsWriter.h"

#include "physics/world/Measures.h"
#include "sandbox/commands/CommandError.h"
#include "sandbox/output/NumberFormat.h"

#include <cmath>

namespace tether::sandbox {

void writeMetricsHeader(std::ostream& out) {
  out << "step,time,max_error,rms_error,kinetic_energy,potential_energy,energy\n";
}

template <int D>
void writeMetricsLine(std::ostream& out, const World<D>& world) {
  const ConstraintErrorSummary errors = constraintErrors(world);
  const double kinetic = kineticEnergy(world), potential = potentialEnergy(world);
  // A state can be finite while its energy overflows (a speed of 1e200 squared).
  for (double value : {errors.max, errors.rms, kinetic, potential, kinetic + potential}) {
    if (!std::isfinite(value)) {
      throw CommandError("the simulation diverged: its error or energy is not finite at step " +
                             std::to_string(world.stepCount()) + "; no output written",
                         exitDiverged);
    }
  }
  out << world.stepCount() << ',' << formatNumber(world.time()) << ',' << formatNumber(errors.max)
      << ',' << formatNumber(errors.rms) << ',' << formatNumber(kinetic) << ','
      << formatNumber(potential) << ',' << formatNumber(kinetic + potential) << '\n';
}

template void writeMetricsLine<2>(std::ostream&, const World<2>&);
template void writeMetricsLine<3>(std::ostream&, const World<3>&);

}  // namespace tether::sandbox
