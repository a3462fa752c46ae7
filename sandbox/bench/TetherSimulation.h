#pragma once
// Tether's own world as a bench simulation. Profiling times the solver's phases from
// outside, by stepping phase by phase (World::advancePhase, the same loop step() runs)
// and reading the clock only where the step enters or leaves them.

#include "sandbox/bench/BenchSimulation.h"

namespace tether::sandbox {

template <int D>
class TetherSimulation final : public BenchSimulation<D> {
 public:
  TetherSimulation(World<D> world, const Contender& contender, const Effort& effort);
  void step() override;
  void setProfiling(bool on) override { profiling_ = on; }
  SolverSeconds solverSeconds() const override { return seconds_; }
  void copyState(World<D>& mirror) const override;

 private:
  World<D> world_;
  bool profiling_ = false;
  SolverSeconds seconds_{0.0, 0.0};
};

extern template class TetherSimulation<2>;
extern template class TetherSimulation<3>;

}  // namespace tether::sandbox
