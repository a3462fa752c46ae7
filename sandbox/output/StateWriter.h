#pragma once
// The final state file (--state-out): what every body and constraint ended as (the
// public part, as the interface defines it), and under "resume" everything the next step
// depends on (WorldState.h), so that `run --resume FILE` steps on bit for bit as a run
// that never stopped (StateReader.h reads it back).

#include <ostream>

#include "physics/scene/Scene.h"

namespace tether::sandbox {

// Throws CommandError (status 3, the simulation diverged) when a number to be written is
// not finite: an energy that overflowed, a velocity of infinity.
template <int D>
void writeState(std::ostream& out, const SceneInfo& info, const World<D>& world);

}  // namespace tether::sandbox
