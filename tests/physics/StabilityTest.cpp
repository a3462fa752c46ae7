// Solvers on the cases where they gave a wrong lesson (issue 13), against references
// they do not produce: the exact static equilibrium the scenes start in (every joint
// error 0), the exact discrete catenary, the direct solution, the scene's initial error.
//   P4 (tests/data/p4_loaded_bridge.json): 20 planks of 1 kg, 100 kg at the middle node,
//      started in its exact equilibrium (bench scene, HARD_CASES P4)
//   P3 (tests/data/p3_load_1000.json): 10 links of 1 kg, 1000 kg below, at rest
//   damped chain (tests/data/damped_chain.json): 15 beads of 1 kg on 16 rods of 2.5 m
//      over 30 m, linear damping 0.5/s, 20 iterations, beta 0.2

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "physics/constraints/DistanceConstraint.h"
#include "physics/solvers/SolverFactory.h"
#include "physics/world/Measures.h"
#include "tests/support/SceneFiles.h"
#include "tests/support/TestWorlds.h"

namespace tether {
namespace {

std::string dataScene(const std::string& name) { return std::string(TETHER_TEST_DATA_DIR) + "/" + name + ".json"; }

struct RunResult {
  double endError = 0.0;  // max joint error at the end
  double runError = 0.0;  // max joint error over the run
  bool finite = true;
};

// Runs a 2D scene file for `seconds` with the settings changed by `configure`.
template <class Configure>
RunResult runScene(const std::string& path, double seconds, Configure configure) {
  Scene scene = testing::loadSceneFileWith(path, [&](auto& settings) { configure(settings.solver); });
  World<2>& world = std::get<World<2>>(scene.world);
  RunResult result;
  const long steps = std::lround(seconds / world.settings().dt);
  for (long i = 0; i < steps && result.finite; ++i) {
    world.step();
    result.finite = world.isFinite();
    result.runError = std::max(result.runError, constraintErrors(world).max);
  }
  result.endError = result.finite ? constraintErrors(world).max : INFINITY;
  return result;
}

// Soft step on P4. Before, the relax pass solved J v = 0 with the Jacobian of the
// substep's start after the positions had moved: at 1 substep the bridge tore (8.7 m at
// 1 iteration, 36 m at 8, worse with every iteration). Relaxed at the current poses, and
// with each pin's two rows solved as one block (RowBlocks.h), the bridge sinks onto the
// soft rows' own stretch and swings there; the worst error over the run falls as the
// iterations grow. At 2 substeps (30 Hz rows) it holds within 15 cm, at 4 (60 Hz) 5 cm.
TEST(Stability, SoftStepHoldsTheLoadedBridgeAndMoreIterationsNeverHurt) {
  double previous = INFINITY;
  for (int iterations : {1, 2, 4, 8, 16, 32}) {
    const RunResult r = runScene(dataScene("p4_loaded_bridge"), 10.0, [&](SolverSettings& s) {
      s.type = "soft-step";
      s.iterations = iterations;
      s.substeps = 1;
    });
    ASSERT_TRUE(r.finite) << iterations;
    EXPECT_LT(r.endError, 0.5) << iterations << " iterations";
    EXPECT_LE(r.runError, previous * 1.001) << iterations << " iterations: more iterations made it worse";
    previous = r.runError;
  }
  for (int substeps : {2, 4}) {
    for (int iterations : {1, 4, 32}) {
      const RunResult r = runScene(dataScene("p4_loaded_bridge"), 10.0, [&](SolverSettings& s) {
        s.type = "soft-step";
        s.iterations = iterations;
        s.substeps = substeps;
      });
      EXPECT_LT(r.endError, substeps == 2 ? 0.15 : 0.05) << iterations << " iterations, " << substeps << " substeps";
    }
  }
}

// What soft step at 1 substep cannot do better: at rest every soft update is zero,
// -massScale K^-1 (b C) - impulseScale lambda = 0 with b = omega / (2 zeta + h omega), which
// leaves C = K lambda / (h omega^2) = K F / omega^2 whatever zeta and the iterations (a
// soft row is a spring of stiffness omega^2 / K). With the block solve K is the pin's
// 2 x 2 matrix, here worked out from the bodies: K = sum_b (1/m_b) I + (1/I_b) r_b' r_b'^T
// (r' = r turned by 90 degrees). On P4 at 1 substep (omega = 2 pi 15 Hz, the cap at a
// quarter of the step rate) the middle pin, whose 780 N pulls across the plank it sits
// on, stretches 0.42 m; every other plank pin 0.18-0.19 m (K = 2/kg along its plank).
TEST(Stability, SoftStepRestsOnTheSoftRowsOwnStretch) {
  Scene scene = testing::loadSceneFileWith(dataScene("p4_loaded_bridge"), [](auto& settings) {
    settings.solver.type = "soft-step";
    settings.solver.iterations = 32;
    settings.solver.substeps = 1;
  });
  World<2>& world = std::get<World<2>>(scene.world);
  const auto& settings = world.settings();
  for (int i = 0; i < 1800; ++i) world.step();  // 30 s
  ASSERT_LT(kineticEnergy(world), 1e-3);
  const double h = settings.dt;
  const double omega = 2.0 * std::numbers::pi * std::min(settings.solver.hertz, 0.25 / h);
  const auto bodies = world.bodies();
  const auto rows = world.rows();
  size_t first = 0;
  double largest = 0.0;
  for (const auto& constraint : world.constraints()) {
    ASSERT_EQ(constraint->rowCount(), 2);
    const Row<2>& x = rows[first];
    const Row<2>& y = rows[first + 1];
    Eigen::Matrix2d K = Eigen::Matrix2d::Zero();
    for (const auto& [body, arm] : {std::pair{x.bodyA, x.armA}, std::pair{x.bodyB, x.armB}}) {
      const Body<2>& b = bodies[size_t(body)];
      const Eigen::Vector2d turned(-arm.y(), arm.x());
      K += b.inverseMass * Eigen::Matrix2d::Identity() + b.inverseInertiaWorld * turned * turned.transpose();
    }
    const Eigen::Vector2d C(x.C, y.C), lambda(x.lambda, y.lambda);
    const Eigen::Vector2d expected = -K * lambda / (h * omega * omega);
    EXPECT_LT((C - expected).norm(), 1e-3 * C.norm() + 1e-9) << constraint->name() << ": C " << C.transpose()
                                                             << ", K F / omega^2 " << expected.transpose();
    largest = std::max(largest, C.norm());
    first += 2;
  }
  EXPECT_GT(largest, 0.3);  // the middle pin: above the 30 cm the issue hoped for, at rest
}

// The relax rows are the rows at the poses the positions moved to: a rod's C there is
// its length error measured by hand from the bodies as they are.
TEST(Stability, SoftStepRelaxesWithTheRowsOfTheCurrentPoses) {
  auto settings = testing::settingsWith<2>({2.0, -9.81}, 1.0 / 30.0, 3);
  settings.solver.type = "soft-step";
  World<2> world = testing::hangingChain<2>(4, 0.5, 1.0, settings);
  for (int i = 0; i < 5; ++i) world.step();
  testing::advanceTo(world, StepPhase::RelaxIteration);
  world.advancePhase();  // the first relax iteration builds the rows again, then sweeps
  const auto& rod = dynamic_cast<const DistanceConstraint<2>&>(*world.constraints()[1]);
  const auto bodies = world.bodies();
  const double length = (bodies[size_t(rod.bodyA())].position - bodies[size_t(rod.bodyB())].position).norm();
  EXPECT_NEAR(world.rows()[1].C, length - rod.length(), 1e-12);
  EXPECT_GT(std::abs(world.rows()[1].C), 1e-6);  // the positions have moved off the rod
}

// Split impulse on P3 (M = 1000): Gauss-Seidel with Baumgarte and warm starting blows up
// (the bias impulse stored in lambda is applied again at every warm start); with the
// position correction on pseudo-velocities that are never warm started it stays near
// the exact equilibrium it starts in, at every iteration count.
TEST(Stability, SplitImpulseHoldsTheHeavyLoadWhereBaumgarteBlowsUp) {
  const RunResult baumgarte = runScene(dataScene("p3_load_1000"), 10.0, [](SolverSettings& s) { s.iterations = 8; });
  EXPECT_GT(baumgarte.endError, 1.0);  // the failure the remedy is shown beside
  for (int iterations : {8, 64}) {
    const RunResult split = runScene(dataScene("p3_load_1000"), 10.0, [&](SolverSettings& s) {
      s.iterations = iterations;
      s.stabilisation = Stabilisation::Split;
    });
    ASSERT_TRUE(split.finite) << iterations;
    EXPECT_LT(split.runError, iterations == 8 ? 1.0 : 0.1) << iterations << " iterations";
  }
}

// Jacobi under Baumgarte on the damped hanging chain does not come to rest (the
// failure the README explains; CatenaryTest shows it resting with split impulse, its
// automatic stabilisation).
TEST(Stability, JacobiUnderBaumgarteKeepsTheDampedChainSwinging) {
  Scene scene = testing::loadSceneFileWith(dataScene("damped_chain"),
                                           [](auto& settings) { settings.solver.stabilisation = Stabilisation::Baumgarte; });
  World<2>& world = std::get<World<2>>(scene.world);
  for (int i = 0; i < 6000; ++i) world.step();  // 100 s
  EXPECT_GT(kineticEnergy(world), 1e-3);  // a resting chain would be at 1e-20 J
}

// Jacobi on a grid: an 8 x 8 braced net of beads (tests/data/braced_net.json, rods along
// rows, columns and both diagonals: a rigid plate) hung from its top corners where it
// rests. The exact answer is the start: every rod at its length, nothing moving. Under
// Baumgarte no relaxation serves both this grid and the damped chain (omega 0.9 rests the
// chain and blows the grid up within a second; 0.5 blows it up within 20 s and leaves the
// chain swinging); with split impulse (Jacobi's automatic stabilisation) it stays put.
TEST(Stability, JacobiKeepsABracedGridAtRestWithSplitImpulseAndNotUnderBaumgarte) {
  for (const Stabilisation stabilisation : {Stabilisation::Auto, Stabilisation::Baumgarte}) {
    Scene scene = testing::loadSceneFileWith(dataScene("braced_net"),
                                             [&](auto& settings) { settings.solver.stabilisation = stabilisation; });
    World<2>& world = std::get<World<2>>(scene.world);
    const std::vector<Body<2>> start(world.bodies().begin(), world.bodies().end());
    double energy = 0.0, drift = 0.0;
    for (int i = 0; i < 1800 && std::isfinite(energy) && energy < 1e6; ++i) {  // 30 s
      world.step();
      energy = kineticEnergy(world);
    }
    for (size_t b = 0; b < start.size(); ++b) drift = std::max(drift, (world.bodies()[b].position - start[b].position).norm());
    if (stabilisation == Stabilisation::Auto) {
      EXPECT_LT(drift, 1e-9) << "split impulse";
      EXPECT_LT(energy, 1e-12) << "split impulse";
    } else {
      EXPECT_FALSE(drift < 1e-3 && energy < 1e-3) << "Baumgarte: it no longer fails; the README says it does";
    }
  }
}

// The trace's residual is the row's |J v + b| after the whole sweep: on P3 cold at 64
// iterations (lambda still far from the exact answer: the 1000:1 load converges slowly)
// it falls, and says the solve is unfinished. (Measured right after each row's own
// update, as it was, it read below 1e-15 in every iteration.)
TEST(Stability, TraceResidualFallsAsTheSolverConverges) {
  Scene scene = testing::loadSceneFileWith(dataScene("p3_load_1000"), [](auto& settings) {
    settings.solver.iterations = 64;
    settings.solver.warmStart = false;
  });
  World<2>& world = std::get<World<2>>(scene.world);
  struct Sink final : TraceSink {
    void record(const TracePoint& where, const RowIterationRecord& row) override {
      if (size_t(where.iteration) > worst.size()) worst.resize(size_t(where.iteration), 0.0);
      double& w = worst[size_t(where.iteration - 1)];
      w = std::max(w, row.residual);
      if (where.iteration == 64) farFromExact = std::max(farFromExact, std::abs(row.lambda - row.exactLambda));
    }
    std::vector<double> worst;
    double farFromExact = 0.0;
  } sink;
  world.setTraceSink(&sink);
  world.step();
  ASSERT_EQ(sink.worst.size(), 64u);
  EXPECT_GT(sink.farFromExact, 0.1);  // unconverged after 64 iterations
  EXPECT_GT(sink.worst[63], 1e-4);    // and the residual says so
  EXPECT_LT(sink.worst[63], 0.5 * sink.worst[0]);
  EXPECT_LT(sink.worst[63], sink.worst[7]);
}

// The direct solver on the course tutorial's bridge (rods all 10 too short on a straight
// line, K nearly singular): no step leaves max |C| above the error the scene starts with
// (but for round-off and the first step's sag under gravity, 6e-10 of it, which no
// Newton step can take out while the line is straight and K singular).
TEST(Stability, DirectSolverNeverMakesTheTutorialBridgeWorseThanItStarts) {
  Scene scene = testing::loadSceneFileWith(testing::builtinScenePath("seed_rope_bridge"),
                                           [](auto& settings) { settings.solver.type = "direct"; });
  World<3>& world = std::get<World<3>>(scene.world);
  const double initial = constraintErrors(world).max;
  ASSERT_GT(initial, 1.0);
  for (int i = 0; i < 1200; ++i) {
    world.step();
    ASSERT_LE(constraintErrors(world).max, initial * (1 + 1e-8)) << "step " << i + 1;
  }
  EXPECT_LT(constraintErrors(world).max, 1e-9);
}

// Split impulse under every solver: the ones with a stabilisation of their own (soft
// step, XPBD, AVBD, the tutorial's) run no split pass; with or without one, every solver
// holds a 10-link chain (C = 0 is the reference) within 10 cm over 2 s.
TEST(Stability, EverySolverRunsWithSplitImpulse) {
  for (const std::string& solver : availableSolvers()) {
    auto settings = testing::settingsWith<2>({0.0, -9.81}, 1.0 / 60.0, 10);
    settings.solver.type = solver;
    settings.solver.stabilisation = Stabilisation::Split;
    World<2> world = testing::hangingChain<2>(10, 0.5, 1.0, settings);
    for (int i = 0; i < 120; ++i) world.step();
    ASSERT_TRUE(world.isFinite()) << solver;
    EXPECT_LT(constraintErrors(world).max, 0.1) << solver;
  }
}

}  // namespace
}  // namespace tether
