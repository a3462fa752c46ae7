// Baumgarte stabilisation and substeps against their definitions.
//
// A rod stretched by C0 between a static body and a free one, with no gravity and the
// free body at rest: the one row is solved exactly (J v + b = 0, b = beta C / h), the body
// moves radially, and C shrinks by the factor (1 - beta) every step: C_n = C0 (1 - beta)^n.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "tests/support/TestWorlds.h"

namespace tether {
namespace {

double rodErrorAfter(int steps, double beta, double slop = 0.0) {
  auto settings = testing::settingsWith<2>({0.0, 0.0}, 1.0 / 60.0, 1, beta);
  settings.solver.slop = slop;
  World<2> world(settings);
  const int anchor = testing::addBody<2>(world, "anchor", Shape<2>::point(), {0.0, 0.0}, 0.0);
  const int bob = testing::addBody<2>(world, "bob", Shape<2>::point(), {1.1, 0.0}, 2.0);
  testing::addRod(world, anchor, bob, 1.0);
  for (int i = 0; i < steps; ++i) world.step();
  return world.constraints()[0]->positionError(world.bodies());
}

TEST(Baumgarte, ErrorDecaysByOneMinusBetaPerStep) {
  for (double beta : {0.05, 0.2, 0.5, 1.0}) {
    for (int n : {1, 5, 20}) {
      EXPECT_NEAR(rodErrorAfter(n, beta), 0.1 * std::pow(1.0 - beta, n), 1e-12) << "beta " << beta << " n " << n;
    }
  }
}

TEST(Baumgarte, ZeroBetaLeavesTheErrorAlone) { EXPECT_NEAR(rodErrorAfter(50, 0.0), 0.1, 1e-12); }

TEST(Baumgarte, SlopIsLeftUncorrected) {
  // Only the error beyond the slop is fed back: C - slop decays, C tends to the slop.
  const double slop = 0.02, beta = 0.3;
  for (int n : {1, 10, 60}) {
    EXPECT_NEAR(rodErrorAfter(n, beta, slop), slop + (0.1 - slop) * std::pow(1.0 - beta, n), 1e-12);
  }
}

TEST(Substeps, SubstepsAreStepsOfDtOverS) {
  // S substeps of a step dt do exactly what S steps of dt / S do.
  using Vec = Eigen::Vector2d;
  auto run = [](double dt, int substeps, int steps) {
    World<2> world = testing::hangingChain<2>(
        8, 0.5, 1.0, testing::settingsWith<2>(Vec(0.0, -9.81), dt, 6, 0.2, true, substeps));
    world.bodies()[3].linearVelocity = Vec(2.0, 0.5);
    for (int i = 0; i < steps; ++i) world.step();
    return world;
  };
  const World<2> substepped = run(1.0 / 60.0, 4, 30);
  const World<2> small = run(1.0 / 60.0 / 4.0, 1, 120);
  for (size_t i = 0; i < substepped.bodies().size(); ++i) {
    EXPECT_EQ(std::memcmp(substepped.bodies()[i].position.data(), small.bodies()[i].position.data(), 2 * sizeof(double)), 0);
  }
  EXPECT_DOUBLE_EQ(substepped.time(), small.time());
}

}  // namespace
}  // namespace tether
