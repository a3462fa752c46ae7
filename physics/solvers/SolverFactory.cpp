#include "physics/solvers/SolverFactory.h"

#include "physics/solvers/GaussSeidelSolver.h"

namespace tether {

const std::vector<std::string>& availableSolvers() {
  static const std::vector<std::string> names = {"gauss-seidel"};
  return names;
}

template <int D>
std::unique_ptr<Solver<D>> makeSolver(std::string_view name) {
  if (name == "gauss-seidel") return std::make_unique<GaussSeidelSolver<D>>();
  return nullptr;
}

template std::unique_ptr<Solver<2>> makeSolver<2>(std::string_view);
template std::unique_ptr<Solver<3>> makeSolver<3>(std::string_view);

}  // namespace tether
