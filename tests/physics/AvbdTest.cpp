// AVBD (AvbdSolver.h) against references it does not produce: the direct solver's
// lambda, the link length of the heavy rope, the pendulum's energy, the geometric
// stiffness against a finite difference of J.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "physics/solvers/GeometricStiffness.h"
#include "physics/world/Measures.h"
#include "tests/support/SceneFiles.h"
#include "tests/support/TestWorlds.h"

namespace tether {
namespace {

using testing::settingsWith;

// The largest |lambda - exact_lambda| over the rows in the last iteration of one step.
struct LastIterationGap final : TraceSink {
  void record(const TracePoint& where, const RowIterationRecord& row) override {
    if (where.iteration != last) return;
    if (!std::isfinite(row.exactLambda)) missing = true;
    worst = std::max(worst, std::abs(row.lambda - row.exactLambda));
    largest = std::max(largest, std::abs(row.exactLambda));
  }
  int last = 0;
  double worst = 0.0, largest = 0.0;
  bool missing = false;
};

// The gap to the direct solution (relative) after 5, 50 and 500 iterations: it falls,
// tenfold from 50 to 500, to below 1e-3.
template <class GapAfter>
void expectGapFallsWithIterations(GapAfter gapAfter) {
  const double gap5 = gapAfter(5), gap50 = gapAfter(50), gap500 = gapAfter(500);
  EXPECT_LT(gap50, 0.5 * gap5);
  EXPECT_LT(gap500, 0.1 * gap50);
  EXPECT_LT(gap500, 1e-3);
}

// A chain hanging at rest, one step from rest without warm start: AVBD's lambda (-h f)
// approaches the direct solver's answer for the same rows (the weight below each rod,
// times h) as the iterations grow.
TEST(Avbd, ChainAtRestApproachesTheDirectSolution) {
  auto gapAfter = [](int iterations) {
    auto settings = settingsWith<2>({0.0, -9.81}, 1.0 / 60.0, iterations, 0.1, false);
    settings.solver.type = "avbd";
    World<2> world = testing::hangingChain<2>(10, 0.5, 1.0, settings);
    LastIterationGap sink;
    sink.last = iterations;
    world.setTraceSink(&sink);
    world.step();
    EXPECT_FALSE(sink.missing);
    EXPECT_NEAR(sink.largest, 10 * 9.81 / 60.0, 1e-9);  // the top rod carries all ten links
    return sink.worst / sink.largest;
  };
  expectGapFallsWithIterations(gapAfter);
}

// The same in 3D (6x6 blocks, the quaternion turned by the small-rotation update), on a
// chain of boxes on ball sockets at their corners: rows with arms, so with curvature.
TEST(Avbd, BoxChainIn3DApproachesTheDirectSolution) {
  auto gapAfter = [](int iterations) {
    auto settings = settingsWith<3>({0.0, -9.81, 0.0}, 1.0 / 60.0, iterations, 0.1, false);
    settings.solver.type = "avbd";
    World<3> world(settings);
    int previous = testing::addBody<3>(world, "pin", Shape<3>::point(), Eigen::Vector3d::Zero(), 0.0);
    for (int i = 1; i <= 6; ++i) {
      const int link = testing::addBody<3>(world, "box" + std::to_string(i), Shape<3>::box({0.1, 0.25, 0.1}),
                                           Eigen::Vector3d(0.0, -0.5 * i + 0.25, 0.0), 1.0);
      const Eigen::Vector3d top(0.0, 0.25, 0.0), bottom(0.0, -0.25, 0.0);
      world.addConstraint(std::make_unique<BallSocketConstraint<3>>("pin" + std::to_string(i), previous, link,
                                                                    i == 1 ? Eigen::Vector3d::Zero() : bottom, top));
      previous = link;
    }
    LastIterationGap sink;
    sink.last = iterations;
    world.setTraceSink(&sink);
    world.step();
    EXPECT_FALSE(sink.missing);
    EXPECT_TRUE(world.isFinite());
    return sink.worst / sink.largest;
  };
  expectGapFallsWithIterations(gapAfter);
}

// Warm started over many steps, the chain settles where every rod is at its length and
// carries the weight below it (the direct solver's answer, lambda = m g h per link below),
// the closer the more iterations: at 10 the decay of lambda by alpha gamma per step
// (Eq. 19) leaves the primal pass too few block solves to rebuild it exactly.
TEST(Avbd, WarmStartedChainApproachesItsWeightAsIterationsGrow) {
  auto settle = [](int iterations) {
    auto settings = settingsWith<2>({0.0, -9.81}, 1.0 / 60.0, iterations);
    settings.solver.type = "avbd";
    World<2> world = testing::hangingChain<2>(10, 0.5, 1.0, settings);
    for (int i = 0; i < 600; ++i) world.step();
    const double h = world.settings().dt;
    double worst = 0.0;
    for (int k = 0; k < 10; ++k) {
      const double weight = (10 - k) * 9.81 * h;
      worst = std::max(worst, std::abs(-world.rows()[size_t(k)].lambda - weight) / weight);
    }
    return std::pair{constraintErrors(world).max, worst};
  };
  const auto [error10, gap10] = settle(10);
  const auto [error40, gap40] = settle(40);
  const auto [error160, gap160] = settle(160);
  EXPECT_LT(gap40, 0.5 * gap10);
  EXPECT_LT(gap160, 0.5 * gap40);
  EXPECT_LT(error160, error10);
  EXPECT_LT(error10, 2e-3);  // 0.4% of a link
}

// HARD_CASES 13: 20 links of 0.5 kg and a 900 kg block (1,800:1) at dt 1/60 and 10
// iterations. Every pin joint stays within 1% of the 1 m link length over the whole run
// (the sequential impulse solvers tear it by tens of metres).
TEST(Avbd, HeavyRopeKeepsEveryJointWithinOnePercent) {
  Scene scene = testing::loadSceneFileWith(testing::builtinScenePath("heavy_rope"), [](auto& settings) {
    settings.solver.type = "avbd";
    settings.solver.iterations = 10;
    settings.dt = 1.0 / 60.0;
  });
  World<2>& world = std::get<World<2>>(scene.world);
  double worst = 0.0;
  for (int i = 0; i < 600; ++i) {
    world.step();
    worst = std::max(worst, constraintErrors(world).max);
  }
  ASSERT_TRUE(world.isFinite());
  EXPECT_LT(worst, 0.01);
}

// The pendulum (1 kg on a 1 m rod from horizontal): BDF1 only takes energy away, never adds.
TEST(Avbd, PendulumEnergyDoesNotGrow) {
  Scene scene = testing::loadSceneFileWith(testing::builtinScenePath("pendulum"),
                                           [](auto& settings) { settings.solver.type = "avbd"; });
  World<2>& world = std::get<World<2>>(scene.world);
  const double start = kineticEnergy(world) + potentialEnergy(world);
  double highest = start, lowest = start;
  for (int i = 0; i < 600; ++i) {
    world.step();
    const double energy = kineticEnergy(world) + potentialEnergy(world);
    highest = std::max(highest, energy);
    lowest = std::min(lowest, energy);
  }
  EXPECT_LE(highest, start + 1e-3 * std::abs(lowest - start) + 1e-9);
  EXPECT_LT(lowest, start);  // and it does lose some (implicit Euler)
  EXPECT_LT(constraintErrors(world).max, 1e-3);
}

// The same scene and settings give the same bits, and a saved state (the penalties with
// it) steps on exactly as the world it came from.
TEST(Avbd, SavedStateStepsOnIdentically) {
  auto make = [] {
    auto settings = settingsWith<2>({3.0, -9.81}, 1.0 / 60.0, 10);
    settings.solver.type = "avbd";
    return testing::hangingChain<2>(8, 0.5, 1.0, settings);
  };
  World<2> first = make();
  for (int i = 0; i < 30; ++i) first.step();
  const WorldState<2> state = first.saveState();
  EXPECT_EQ(state.solver.size(), first.rows().size());
  World<2> second = make();
  second.restoreState(state);
  for (int i = 0; i < 30; ++i) {
    first.step();
    second.step();
  }
  for (size_t b = 0; b < first.bodies().size(); ++b) {
    EXPECT_EQ(first.bodies()[b].position, second.bodies()[b].position) << b;
  }
}

// The lumped curvature is the column norms of d^2C/dq^2, checked against a finite
// difference of J for a distance row (n turns with the anchors) on a turned body.
TEST(Avbd, LumpedHessianMatchesAFiniteDifferenceOfTheJacobian) {
  World<2> world(settingsWith<2>({0.0, 0.0}, 1.0 / 60.0, 1));
  const int a = testing::addBody<2>(world, "a", Shape<2>::box({0.5, 0.2}), {0.0, 0.0}, 1.0);
  const int b = testing::addBody<2>(world, "b", Shape<2>::box({0.5, 0.2}), {1.3, 0.4}, 1.0);
  world.bodies()[size_t(b)].rotation = 0.7;
  world.bodies()[size_t(b)].updateWorldInertia();
  DistanceConstraint<2> rod("rod", a, b, {0.4, 0.1}, {-0.3, 0.15}, 1.0);
  std::vector<Body<2>> bodies(world.bodies().begin(), world.bodies().end());
  Row<2> row;
  rod.buildRows(bodies, &row);
  const BodyVector<2> lumped = lumpedHessian(row, true);
  // H column k = (J(q + eps e_k) - J(q - eps e_k)) / (2 eps), on body B.
  const double eps = 1e-6;
  for (int k = 0; k < 3; ++k) {
    BodyVector<2> plus = BodyVector<2>::Zero(), minus = BodyVector<2>::Zero();
    for (int sign : {1, -1}) {
      std::vector<Body<2>> moved = bodies;
      Body<2>& body = moved[size_t(b)];
      if (k < 2) body.position[k] += sign * eps;
      else body.rotation += sign * eps;
      body.updateWorldInertia();
      Row<2> r;
      rod.buildRows(moved, &r);
      BodyVector<2> J(r.linearB.x(), r.linearB.y(), r.angularB);
      (sign > 0 ? plus : minus) = J;
    }
    EXPECT_NEAR(lumped[k], ((plus - minus) / (2 * eps)).norm(), 1e-6) << "column " << k;
  }
}

}  // namespace
}  // namespace tether
