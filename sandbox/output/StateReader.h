#pragma once
// Reads back what StateWriter wrote under "resume": the state a world of the same scene
// steps on from (`sandbox run SCENE --resume STATE.json`). Every field is checked; a
// state file of another scene, or edited into nonsense, is refused with one line naming
// the file and the field.

#include <string>

#include "physics/scene/Scene.h"

namespace tether::sandbox {

// Reads the file at path and restores it into world (loaded from the scene `info`
// describes). Throws CommandError.
template <int D>
void resumeFromState(const std::string& path, const SceneInfo& info, World<D>& world);

}  // namespace tether::sandbox
