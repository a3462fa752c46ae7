#include "sandbox/bench/Contenders.h"

#include "physics/solvers/SolverFactory.h"

namespace tether::sandbox {

namespace {

// Solvers whose iterations mean nothing once the rows are solved exactly, or that are
// run as one iteration per substep.
bool substepsOnly(const Contender& c) {
  return c.id == "direct" || c.id == "bullet-mlcp" || c.id == "bullet-multibody";
}

// Every pair of iteration and substep counts, up to 256 iterations per step (more buys
// nothing the corners of the sweep do not already show, at a great cost in time).
std::vector<Effort> grid(const std::vector<int>& iterations, const std::vector<int>& substeps, int positionIterations) {
  std::vector<Effort> efforts;
  for (int s : substeps) {
    for (int i : iterations) {
      if (i * s <= 256) efforts.push_back({i, s, positionIterations});
    }
  }
  return efforts;
}

}  // namespace

std::vector<Contender> allContenders() {
  std::vector<Contender> contenders;
  for (const std::string& solver : availableSolvers()) contenders.push_back({solver, "tether", solver, false, ""});
  contenders.push_back({"gauss-seidel-colour", "tether", "gauss-seidel", false, "colour"});
  contenders.push_back({"soft-step-colour", "tether", "soft-step", false, "colour"});
  contenders.push_back({"box2d", "box2d 2.4.1", "sequential impulse", true, ""});
  contenders.push_back({"bullet-si", "bullet 3.24", "sequential impulse", true, ""});
  contenders.push_back({"bullet-mlcp", "bullet 3.24", "mlcp dantzig", true, ""});
  contenders.push_back({"bullet-multibody", "bullet 3.24", "multibody", true, ""});
  return contenders;
}

bool contenderBuilt(const Contender& contender) {
  if (contender.id == "box2d") {
#ifdef TETHER_HAVE_BOX2D
    return true;
#else
    return false;
#endif
  }
  if (contender.peer) {
#ifdef TETHER_HAVE_BULLET
    return true;
#else
    return false;
#endif
  }
  return true;
}

std::string missingPackage(const Contender& contender) {
  if (!contender.peer) return "";
  return contender.id == "box2d" ? "libbox2d-dev" : "libbullet-dev";
}

std::vector<Effort> effortSweep(const Contender& c, bool quick) {
  const std::vector<int> iterations = quick ? std::vector<int>{2, 8, 32} : std::vector<int>{1, 2, 4, 8, 16, 32, 64};
  if (substepsOnly(c)) return grid({1}, quick ? std::vector<int>{1, 4} : std::vector<int>{1, 2, 4, 8, 16}, 0);
  if (c.id == "tutorial") return grid(iterations, {1}, 0);
  if (c.id == "xpbd") {  // small steps: one iteration per substep, then a few more
    auto efforts = grid({1}, quick ? std::vector<int>{1, 4, 16} : std::vector<int>{1, 2, 4, 8, 16}, 0);
    if (!quick) {
      for (int i : {2, 4, 8}) efforts.push_back({i, 4, 0});
    }
    return efforts;
  }
  if (c.solver == "soft-step") {  // Box2D v3 runs 4 substeps of 1 iteration (and 1 relax)
    return grid(quick ? std::vector<int>{1, 4} : std::vector<int>{1, 2, 4, 8, 16, 32},
                quick ? std::vector<int>{1, 4} : std::vector<int>{1, 4, 16}, 0);
  }
  if (c.id == "avbd") {  // its iterations are block solves per body: about 10x a row sweep
    return grid(quick ? std::vector<int>{2, 8, 32} : std::vector<int>{1, 2, 4, 8, 16, 32},
                quick ? std::vector<int>{1} : std::vector<int>{1, 4}, 0);
  }
  if (c.id == "position-projection" || c.id == "box2d") {
    auto efforts = grid(iterations, quick ? std::vector<int>{1} : std::vector<int>{1, 4}, 3);
    if (!quick) {
      for (int p : {0, 1, 8}) efforts.push_back({8, 1, p});  // the position iterations themselves
      efforts.push_back({64, 1, 8});
    } else {
      efforts.push_back({64, 1, 8});
    }
    return efforts;
  }
  // gauss-seidel, jacobi, bullet-si
  return grid(iterations, quick ? std::vector<int>{1, 4} : std::vector<int>{1, 4, 16}, 0);
}

Effort everydayEffort(const Contender& c) {
  if (substepsOnly(c)) return {1, 1, 0};
  if (c.solver == "soft-step") return {1, 4, 0};
  if (c.id == "xpbd") return {1, 8, 0};
  if (c.id == "position-projection" || c.id == "box2d") return {8, 1, 3};
  return {8, 1, 0};
}

std::string effortLabel(const Contender& c, const Effort& e) {
  std::string label;
  if (substepsOnly(c)) {
    label = std::to_string(e.substeps) + " sub";
    return label;
  }
  if (c.id == "box2d") {
    label = std::to_string(e.iterations) + "+" + std::to_string(e.positionIterations);
  } else {
    label = std::to_string(e.iterations) + " it";
    if (c.id == "position-projection") label += " + " + std::to_string(e.positionIterations) + " pos";
  }
  if (e.substeps > 1) label += " x " + std::to_string(e.substeps) + " sub";
  return label;
}

}  // namespace tether::sandbox
