#pragma once
// The final state file (--state-out), as INTERFACE.md defines it.

#include <ostream>

#include "physics/scene/Scene.h"

namespace tether::sandbox {

template <int D>
void writeState(std::ostream& out, const SceneInfo& info, const World<D>& world);

}  // namespace tether::sandbox
