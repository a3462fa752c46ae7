#pragma once
// One engine running one scene at one effort, as the bench drives it: step, say how long
// the solver took, and copy the bodies' state into a Tether world of the same scene
// (the mirror), where every engine's result is measured by the same code.

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "physics/world/World.h"
#include "sandbox/bench/Contenders.h"

namespace tether::sandbox {

// Seconds the solver took since the simulation was made, counted while profiling: all
// of it, and its velocity iterations alone (NaN where an engine does not tell).
struct SolverSeconds {
  double solver = std::numeric_limits<double>::quiet_NaN();
  double velocity = std::numeric_limits<double>::quiet_NaN();
};

template <int D>
class BenchSimulation {
 public:
  virtual ~BenchSimulation() = default;
  virtual void step() = 0;  // one step of the scene's dt
  // Profiling costs a few clock reads per substep; the bench times steps without it.
  virtual void setProfiling(bool) {}
  virtual SolverSeconds solverSeconds() const { return {}; }
  // Positions, rotations and velocities of every body, in the mirror's body order.
  virtual void copyState(World<D>& mirror) const = 0;
};

// A scene an engine cannot build (a constraint type it has no joint for): the bench
// skips that engine on that scene and says why.
class Unsupported : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The simulation of a contender at an effort, built from the mirror (a freshly loaded
// world of the scene, not yet stepped). Throws Unsupported.
template <int D>
std::unique_ptr<BenchSimulation<D>> makeSimulation(const Contender& contender, const Effort& effort, World<D> fresh);

}  // namespace tether::sandbox
