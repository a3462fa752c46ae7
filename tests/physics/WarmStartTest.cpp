// Warm starting: a chain hanging at rest needs the same impulses every step, so
// starting from the last step's lambda leaves almost nothing to solve, while starting
// from zero needs many Gauss-Seidel sweeps to carry the weight of the chain up to the
// pin. Both worlds are the same, settled the same way, until the measured step.

#include <gtest/gtest.h>

#include "physics/world/Measures.h"
#include "tests/support/TestWorlds.h"

namespace tether {
namespace {

// Steps the world one phase at a time through one step, and returns how many solver
// iterations it took until the velocity residual max |J v + b| fell below tolerance
// (0: the warm start alone was enough; -1: never within the step).
int iterationsToReach(World<2>& world, double tolerance) {
  while (world.phase() != StepPhase::SolveIteration) world.advancePhase();  // through warm start
  int needed = maxVelocityResidual(world) < tolerance ? 0 : -1;
  while (world.phase() == StepPhase::SolveIteration) {
    world.advancePhase();
    if (needed < 0 && maxVelocityResidual(world) < tolerance) needed = world.iterationsDone();
  }
  world.step();  // the rest of the step
  return needed;
}

World<2> settledChain(bool warmStartOnMeasuredStep) {
  auto settings = testing::settingsWith<2>({0.0, -9.81}, 1.0 / 60.0, 40);
  World<2> world = testing::hangingChain<2>(20, 0.5, 1.0, settings);
  for (int i = 0; i < 120; ++i) world.step();
  settings.solver.iterations = 2000;
  settings.solver.warmStart = warmStartOnMeasuredStep;
  world.setSettings(settings);
  return world;
}

TEST(WarmStart, ReducesIterationsNeededAtRest) {
  const double tolerance = 1e-6;  // m/s
  World<2> warm = settledChain(true);
  World<2> cold = settledChain(false);
  const int warmIterations = iterationsToReach(warm, tolerance);
  const int coldIterations = iterationsToReach(cold, tolerance);
  ASSERT_GE(coldIterations, 0) << "cold start never reached the tolerance";
  ASSERT_GE(warmIterations, 0);
  EXPECT_LT(warmIterations * 5, coldIterations)
      << "warm " << warmIterations << " iterations, cold " << coldIterations;
}

}  // namespace
}  // namespace tether
