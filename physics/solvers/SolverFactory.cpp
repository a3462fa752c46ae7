#include "physics/solvers/SolverFactory.h"

#include "physics/solvers/AvbdSolver.h"
#include "physics/solvers/DirectSolver.h"
#include "physics/solvers/GaussSeidelSolver.h"
#include "physics/solvers/JacobiSolver.h"
#include "physics/solvers/SoftStepSolver.h"
#include "physics/solvers/TutorialSolver.h"
#include "physics/solvers/XpbdSolver.h"

namespace tether {

const std::vector<std::string>& availableSolvers() {
  static const std::vector<std::string> names = {"gauss-seidel", "jacobi",  "soft-step", "xpbd",
                                                 "position-projection", "avbd", "direct", "tutorial"};
  return names;
}

template <int D>
std::unique_ptr<Solver<D>> makeSolver(std::string_view name) {
  if (name == "gauss-seidel") return std::make_unique<GaussSeidelSolver<D>>();
  if (name == "jacobi") return std::make_unique<JacobiSolver<D>>();
  if (name == "soft-step") return std::make_unique<SoftStepSolver<D>>();
  if (name == "xpbd") return std::make_unique<XpbdSolver<D>>();
  if (name == "position-projection") return std::make_unique<PositionProjectionSolver<D>>();
  if (name == "avbd") return std::make_unique<AvbdSolver<D>>();
  if (name == "direct") return std::make_unique<DirectSolver<D>>();
  if (name == "tutorial") return std::make_unique<TutorialSolver<D>>();
  return nullptr;
}

template std::unique_ptr<Solver<2>> makeSolver<2>(std::string_view);
template std::unique_ptr<Solver<3>> makeSolver<3>(std::string_view);

}  // namespace tether
