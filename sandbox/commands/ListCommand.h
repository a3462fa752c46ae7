#pragma once
// `sandbox list`: the built-in scenes, one line each (id, dimension, size, description).

namespace tether::sandbox {

int listCommand();

}  // namespace tether::sandbox
