#pragma once
// Solvers by the name scene files and --solver use.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "physics/solvers/Solver.h"

namespace tether {

// The names makeSolver accepts, in the order a user should read them.
const std::vector<std::string>& availableSolvers();

// nullptr when the name is not a solver.
template <int D>
std::unique_ptr<Solver<D>> makeSolver(std::string_view name);

}  // namespace tether
