// Built-in hard cases (HARD_CASES.md) against their references.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "physics/world/Measures.h"
#include "tests/support/SceneFiles.h"

namespace tether {
namespace {

TEST(HardCases, FreeFloatingChainConservesMomentum) {
  // Case 9: spun and twisted with no gravity. Rod impulses along the rods between point
  // masses cancel in both sums, so P and L are conserved to round-off, Baumgarte or not.
  Scene scene = testing::loadBuiltinScene("free_floating_chain");
  World<3>& world = std::get<World<3>>(scene.world);
  const Eigen::Vector3d P0 = linearMomentum(world), L0 = angularMomentum(world);
  ASSERT_GT(L0.norm(), 1.0);
  const long steps = std::lround(*scene.info.duration / world.settings().dt);
  for (long i = 0; i < steps; ++i) world.step();
  EXPECT_LT((linearMomentum(world) - P0).norm(), 1e-12);
  EXPECT_LT((angularMomentum(world) - L0).norm(), 1e-11 * L0.norm());
}

TEST(HardCases, FarFromOriginMovesLikeTheChainAtTheOrigin) {
  // Case 12: the same chain at (40000, -35000). Doubles there still resolve 1e-11 m, so
  // the two agree to far below a millimetre until the whip's chaos amplifies round-off.
  Scene far = testing::loadBuiltinScene("far_from_origin");
  Scene near = testing::loadBuiltinScene("hanging_chain");
  World<2>& a = std::get<World<2>>(far.world);
  World<2>& b = std::get<World<2>>(near.world);
  const Eigen::Vector2d offset = a.bodies()[0].position - b.bodies()[0].position;
  ASSERT_EQ(offset, Eigen::Vector2d(40000, -35000));
  for (int i = 0; i < 120; ++i) {
    a.step();
    b.step();
  }
  for (size_t i = 0; i < a.bodies().size(); ++i) {
    EXPECT_LT((a.bodies()[i].position - offset - b.bodies()[i].position).norm(), 1e-8) << a.bodies()[i].name;
  }
  EXPECT_NEAR(constraintErrors(a).max, constraintErrors(b).max, 1e-8);
}

TEST(HardCases, LoadedChainCarriesTheWeightBelowEachRod) {
  // P3 with a 100 kg load: at rest the rod above link k carries the weight of everything
  // below it. Gauss-Seidel converges there given enough iterations (the built-in settings,
  // 8 iterations and beta 0.1 with warm starting, do not: see the README).
  Scene scene = testing::loadBuiltinScene("loaded_chain");
  World<2>& world = std::get<World<2>>(scene.world);
  WorldSettings<2> settings = world.settings();
  settings.solver.iterations = 200;
  settings.solver.beta = 0.01;
  world.setSettings(settings);
  for (int i = 0; i < 600; ++i) world.step();
  const double g = -settings.gravity.y(), dt = settings.dt;
  const auto bodies = world.bodies();
  double massBelow = 0.0;
  for (int j = int(world.constraints().size()) - 1; j >= 0; --j) {
    const Constraint<2>& rod = *world.constraints()[size_t(j)];
    massBelow += 1.0 / bodies[size_t(rod.bodyB())].inverseMass;
    const double tension = -rod.lastStepImpulse()[0] / dt;
    EXPECT_NEAR(tension, massBelow * g, 1e-5 * massBelow * g) << rod.name();
  }
  EXPECT_DOUBLE_EQ(massBelow, 110.0);
  EXPECT_LT(constraintErrors(world).max, 1e-5);  // 0.002 % of a link
}

// HARD_CASES 11: undamped springs of 5 to 480 Hz stepped at 60 Hz. Implicit soft rows
// cannot gain energy whatever the stiffness (unconditionally stable); they pay with
// numerical damping: each step shrinks the phase-space area by 1 / (1 + h^2 omega^2),
// 0.79 even for the 5 Hz spring, so after 4 s every spring has stopped.
TEST(HardCases, StiffSpringsNeverGainEnergy) {
  for (const std::string solver : {"gauss-seidel", "soft-step", "xpbd", "direct"}) {
    SCOPED_TRACE(solver);
    Scene scene = testing::loadBuiltinScene("stiff_springs");
    auto& world = std::get<World<2>>(scene.world);
    auto settings = world.settings();
    settings.solver.type = solver;
    world.setSettings(settings);
    double previous = kineticEnergy(world) + potentialEnergy(world);
    const double start = previous;
    for (int step = 0; step < 240; ++step) {
      world.step();
      const double energy = kineticEnergy(world) + potentialEnergy(world);
      ASSERT_LE(energy, previous * (1.0 + 1e-9) + 1e-12) << "step " << step;
      previous = energy;
    }
    EXPECT_LT(previous, 1e-3 * start);  // damped out
  }
}

// HARD_CASES 15: springs in series, stiffness alternating 1e3 and 1e6 N/m. Stable, no
// energy gained, and the masses end at the static deflection of springs in series
// (solved by hand: T_i - T_(i+1) = m g with T_i = k_i (stretch of spring i)).
TEST(HardCases, SpringRatioSettlesAtTheStaticDeflection) {
  const double expected[6] = {5.970570000000157, 4.970550380000156, 3.9607403800002228, 2.9607403800002228, 1.9705503800000703, 0.9705700000000703};
  Scene scene = testing::loadBuiltinScene("spring_ratio");
  auto& world = std::get<World<2>>(scene.world);
  const double start = kineticEnergy(world) + potentialEnergy(world);
  double highest = start;
  for (int step = 0; step < 600; ++step) {
    world.step();
    highest = std::max(highest, kineticEnergy(world) + potentialEnergy(world));
  }
  EXPECT_LE(highest, start + 1e-9 * std::abs(start));
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(world.bodies()[size_t(world.findBody("mass" + std::to_string(i + 1)))].position.y(), expected[i], 2e-3)
        << "mass" << i + 1;
  }
}

// HARD_CASES 16: 20 welded links in a wall. A rigid rod does not droop: the exact solve
// holds the tip within a millimetre of level (the scene's Gauss-Seidel at 8 iterations
// does not; the README's table).
TEST(HardCases, WeldCantileverDoesNotDroopUnderTheExactSolver) {
  Scene scene = testing::loadBuiltinScene("weld_cantilever");
  auto& world = std::get<World<2>>(scene.world);
  auto settings = world.settings();
  settings.solver.type = "direct";
  world.setSettings(settings);
  for (int step = 0; step < 300; ++step) world.step();
  EXPECT_NEAR(world.bodies()[size_t(world.findBody("link20"))].position.y(), 0.0, 1e-3);
  EXPECT_LT(constraintErrors(world).max, 1e-6);
}

}  // namespace
}  // namespace tether
