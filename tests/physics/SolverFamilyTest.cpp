// The solver family against references they do not produce: the exact solution of the
// same rows (ExactRowSolve, itself checked against the residual), a hand computation of
// the tutorial's formulas, and each other.

#include <gtest/gtest.h>

#include <cmath>
#include <string_view>
#include <vector>

#include "physics/scene/SceneLoader.h"
#include "physics/solvers/SolverFactory.h"
#include "physics/world/Measures.h"
#include "tests/support/SceneFiles.h"
#include "tests/support/TestWorlds.h"

namespace tether {
namespace {

using testing::addBody;
using testing::advanceTo;
using testing::settingsWith;

// A chain swinging sideways: rows that disagree, so solvers have work to do.
World<2> swingingChain(int links, const std::string& solver, int iterations) {
  auto settings = settingsWith<2>({6.0, -9.81}, 1.0 / 60.0, iterations, 0.1, false);
  settings.solver.type = solver;
  return testing::hangingChain<2>(links, 0.5, 1.0, settings);
}

// After the direct solver's one iteration, every row's J v + b is zero to round-off.
TEST(Direct, ResidualIsAtRoundOff) {
  for (int links : {5, 50, 500}) {
    World<2> world = swingingChain(links, "direct", 1);
    for (int i = 0; i < 20; ++i) world.step();
    advanceTo(world, StepPhase::SolveIteration);
    const double before = maxVelocityResidual(world);
    world.advancePhase();
    EXPECT_GT(before, 1e-3);
    EXPECT_LT(maxVelocityResidual(world), 1e-10 * std::max(1.0, before)) << links << " links";
  }
}

// A rope held taut and a slack one: the active set keeps lambda <= 0 and J v + b = 0 for
// the taut rope, and leaves the slack rope at lambda = 0.
TEST(Direct, ActiveSetRespectsRopeBounds) {
  World<2> world(settingsWith<2>({0.0, -9.81}, 1.0 / 60.0, 1));
  const int pin = addBody<2>(world, "pin", Shape<2>::point(), {0.0, 0.0}, 0.0);
  const int a = addBody<2>(world, "a", Shape<2>::point(), {0.0, -1.0}, 1.0);
  const int b = addBody<2>(world, "b", Shape<2>::point(), {0.0, -1.5}, 1.0);
  world.addConstraint(std::make_unique<RopeConstraint<2>>("taut", pin, a, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), 1.0));
  world.addConstraint(std::make_unique<RopeConstraint<2>>("slack", a, b, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), 0.8));
  auto settings = world.settings();
  settings.solver.type = "direct";
  world.setSettings(settings);
  advanceTo(world, StepPhase::IntegratePositions);
  const auto rows = world.rows();
  EXPECT_LT(rows[0].lambda, 0.0);
  EXPECT_NEAR(jacobianTimesVelocity<2>(rows[0], world.bodies()) + rows[0].bias, 0.0, 1e-12);
  // b falls freely: the slack rope (0.5 of 0.8 used) does nothing.
  EXPECT_EQ(rows[1].lambda, 0.0);
}

// exact_lambda is the direct answer: Gauss-Seidel's lambda approaches it as iterations
// grow, Jacobi's more slowly (on a chain, rows undo each other's work).
TEST(ExactLambda, GaussSeidelApproachesItFasterThanJacobi) {
  auto errorAfter = [](const std::string& solver, int iterations) {
    World<2> world = swingingChain(12, solver, iterations);
    for (int i = 0; i < 10; ++i) world.step();
    struct Sink final : TraceSink {
      void record(const TracePoint& where, const RowIterationRecord& row) override {
        if (std::string_view(where.phase) != "velocity") return;  // Jacobi's split impulse pass has no exact lambda
        if (where.iteration == last) worst = std::max(worst, std::abs(row.lambda - row.exactLambda));
        if (!std::isfinite(row.exactLambda)) missing = true;
      }
      int last = 0;
      double worst = 0.0;
      bool missing = false;
    } sink;
    sink.last = iterations;
    world.setTraceSink(&sink);
    world.step();
    EXPECT_FALSE(sink.missing);
    return sink.worst;
  };
  const double gs5 = errorAfter("gauss-seidel", 5), gs50 = errorAfter("gauss-seidel", 50),
               gs400 = errorAfter("gauss-seidel", 400);
  const double jacobi50 = errorAfter("jacobi", 50);
  EXPECT_LT(gs50, 0.5 * gs5);
  EXPECT_LT(gs400, 1e-3 * gs5);  // slowly: a 12-link chain, K has a condition number of ~n^2
  EXPECT_GT(jacobi50, 2.0 * gs50);
  EXPECT_LT(errorAfter("direct", 1), 1e-9 * std::max(gs5, 1.0));
}

// Soft step: the steady stretch of a soft rod under load is the spring's, so it falls as
// the soft rows get stiffer (more substeps allow a higher hertz): towards the rigid answer.
TEST(SoftStep, StiffensTowardsTheRigidAnswer) {
  auto restError = [](int substeps) {
    auto settings = settingsWith<2>({0.0, -9.81}, 1.0 / 60.0, 4, 0.1, true, substeps);
    settings.solver.type = "soft-step";
    settings.solver.hertz = 1e6;  // limited to a quarter of the substep rate
    World<2> world = testing::hangingChain<2>(10, 0.5, 1.0, settings);
    for (int i = 0; i < 300; ++i) world.step();
    return constraintErrors(world).max;
  };
  const double e1 = restError(1), e4 = restError(4), e16 = restError(16);
  EXPECT_LT(e4, 0.2 * e1);
  EXPECT_LT(e16, 0.2 * e4);
  EXPECT_LT(e16, 1e-4);
}

// Soft step solves a joint's equality rows as one block (RowBlocks.h): one relax
// iteration leaves both rows of a pin at J v = 0 (its 2 x 2 K solved at once). Row by row,
// the second row's impulse turns the plank and disturbs the first row's J v again.
TEST(SoftStep, OneRelaxIterationSolvesBothRowsOfAPin) {
  Scene scene = loadScene(R"({ "name": "pinned plank", "dimension": 2, "gravity": [0, -9.81], "dt": 0.016666666666666666,
    "solver": { "type": "soft-step", "iterations": 1 },
    "bodies": [
      { "name": "pin", "shape": { "type": "point" }, "position": [0, 0], "static": true },
      { "name": "plank", "shape": { "type": "box", "half_extents": [0.5, 0.1] }, "position": [0.4, 0.3], "orientation": 0.6435,
        "mass": 1, "linear_velocity": [1, 2], "angular_velocity": 3 } ],
    "constraints": [ { "type": "ball_socket", "name": "pin", "a": "pin", "b": "plank", "pivot": [0, 0] } ] })",
                          "plank.json");
  World<2>& world = std::get<World<2>>(scene.world);
  struct Sink final : TraceSink {
    void record(const TracePoint& where, const RowIterationRecord& row) override {
      if (std::string_view(where.phase) == "relax") residuals.push_back(row.residual);
    }
    std::vector<double> residuals;
  } sink;
  world.setTraceSink(&sink);
  advanceTo(world, StepPhase::RelaxIteration);
  world.advancePhase();
  const auto rows = world.rows();
  const auto bodies = world.bodies();
  ASSERT_EQ(rows.size(), 2u);
  const double before = std::abs(rows[0].lambda) + std::abs(rows[1].lambda);
  EXPECT_GT(before, 0.1);  // the pin has had work to do
  for (const Row<2>& row : rows) {
    EXPECT_NEAR(jacobianTimesVelocity<2>(row, bodies), 0.0, 1e-12);
    EXPECT_GT(std::abs(row.bias), 1e-4);  // the position correction the relax pass leaves out
  }
  // The trace's residual of a relax iteration is that of the relax equation, J v = 0.
  ASSERT_EQ(sink.residuals.size(), 2u);
  for (double residual : sink.residuals) EXPECT_LT(residual, 1e-12);
}

// The tutorial's loop by hand: a static pin and one body of inverse mass 5 on a rod of
// length 3 at distance 2 (offset 1), dt = 1/120, 10 iterations, constraint dt = dt / 10,
// bias factor 0.01, gravity -9.8, no damping. Two steps.
TEST(Tutorial, MatchesAHandComputationOfTheTutorialsFormulas) {
  World<3> world(settingsWith<3>({0.0, -9.8, 0.0}, 1.0 / 120.0, 10));
  const int pin = addBody<3>(world, "pin", Shape<3>::box({8, 8, 8}), {0, 0, 0}, 0.0);
  const int link = addBody<3>(world, "link", Shape<3>::box({8, 8, 8}), {2, 0, 0}, 0.2);
  testing::addRod<3>(world, pin, link, 3.0);
  auto settings = world.settings();
  settings.solver.type = "tutorial";
  world.setSettings(settings);

  // The hand computation, in the tutorial's own variables.
  Eigen::Vector3d posA(0, 0, 0), posB(2, 0, 0), vB(0, 0, 0);
  const double inverseMassB = 5.0, dt = 1.0 / 120.0, constraintDt = dt / 10.0;
  for (int step = 0; step < 2; ++step) {
    vB += Eigen::Vector3d(0, -9.8, 0) * dt;  // IntegrateAccel
    for (int iteration = 0; iteration < 10; ++iteration) {
      const Eigen::Vector3d relativePos = posA - posB;
      const double currentDistance = relativePos.norm();
      const double offset = 3.0 - currentDistance;
      const Eigen::Vector3d offsetDir = relativePos.normalized();
      const Eigen::Vector3d relativeVelocity = Eigen::Vector3d::Zero() - vB;
      const double constraintMass = 0.0 + inverseMassB;
      const double velocityDot = relativeVelocity.dot(offsetDir);
      const double bias = -(0.01 / constraintDt) * offset;
      const double lambda = -(velocityDot + bias) / constraintMass;
      vB += -offsetDir * lambda * inverseMassB;  // B gets -offsetDir * lambda
    }
    posB += vB * dt;  // IntegrateVelocity, no damping
    world.step();
    const Body<3>& body = world.bodies()[size_t(link)];
    EXPECT_NEAR((body.position - posB).norm(), 0.0, 1e-12) << "step " << step + 1;
    EXPECT_NEAR((body.linearVelocity - vB).norm(), 0.0, 1e-12) << "step " << step + 1;
  }
}

// (Every solver on every built-in scene: SolverBounds.* in sandbox_tests holds each to
// the README table's max |C| and rms |C|, which includes never diverging.)

// HARD_CASES 6: the long chain and the ball and chain at dt = 1/30 with 2 iterations;
// and 10: a grid of bodies joined by point joints to their neighbours, a few pinned.
// Every solver stays finite (whether it stays accurate is the README's table).
TEST(SolverFamily, LargeTimeStepAndJointGridStayFinite) {
  for (const std::string& solver : availableSolvers()) {
    for (const char* id : {"hanging_chain", "ball_and_chain"}) {
      Scene scene = testing::loadBuiltinScene(id);
      World<2>& world = std::get<World<2>>(scene.world);
      auto settings = world.settings();
      settings.dt = 1.0 / 30.0;
      settings.solver.type = solver;
      settings.solver.iterations = 2;
      world.setSettings(settings);
      for (int i = 0; i < 150 && world.isFinite(); ++i) world.step();
      EXPECT_TRUE(world.isFinite()) << solver << " on " << id << " at dt 1/30";
    }
    auto settings = settingsWith<2>({0.0, -9.81}, 1.0 / 60.0, 8);
    settings.solver.type = solver;
    World<2> grid(settings);
    constexpr int side = 20;
    for (int y = 0; y < side; ++y) {
      for (int x = 0; x < side; ++x) {
        const bool pinned = y == side - 1 && (x == 0 || x == side - 1 || x == side / 2);
        addBody<2>(grid, "b" + std::to_string(x) + "_" + std::to_string(y), Shape<2>::box({0.2, 0.2}),
                   {0.5 * x, 0.5 * y}, pinned ? 0.0 : 1.0);
      }
    }
    for (int y = 0; y < side; ++y) {
      for (int x = 0; x < side; ++x) {
        const int i = y * side + x;
        const Eigen::Vector2d p(0.5 * x, 0.5 * y);
        auto join = [&](int j, const Eigen::Vector2d& pivot) {
          grid.addConstraint(std::make_unique<BallSocketConstraint<2>>(
              "j" + std::to_string(grid.constraints().size()), i, j, pivot - p,
              pivot - grid.bodies()[size_t(j)].position));
        };
        if (x + 1 < side) join(i + 1, p + Eigen::Vector2d(0.25, 0.0));
        if (y + 1 < side) join(i + side, p + Eigen::Vector2d(0.0, 0.25));
      }
    }
    for (int i = 0; i < 120 && grid.isFinite(); ++i) grid.step();
    EXPECT_TRUE(grid.isFinite()) << solver << " on the joint grid";
  }
}

// Gauss-Seidel's order changes the path, not the answer: forward, reverse and shuffled
// sweeps all approach the exact lambda; the shuffled order repeats exactly for a seed.
TEST(GaussSeidelOrder, EveryOrderConvergesAndShuffledRepeats) {
  auto finalGap = [](const std::string& order, unsigned seed) {
    World<2> world = swingingChain(8, "gauss-seidel", 1500);
    auto settings = world.settings();
    settings.solver.order = choiceNamed(order, rowOrderNames).value();
    settings.solver.seed = seed;
    world.setSettings(settings);
    for (int i = 0; i < 5; ++i) world.step();
    struct Sink final : TraceSink {
      void record(const TracePoint& where, const RowIterationRecord& row) override {
        if (where.iteration == 1500) gap = std::max(gap, std::abs(row.lambda - row.exactLambda));
        lambdas.push_back(row.lambda);
      }
      double gap = 0.0;
      std::vector<double> lambdas;
    } sink;
    world.setTraceSink(&sink);
    world.step();
    return std::make_pair(sink.gap, sink.lambdas);
  };
  for (const char* order : {"forward", "reverse", "shuffled"}) EXPECT_LT(finalGap(order, 7).first, 1e-9) << order;
  EXPECT_EQ(finalGap("shuffled", 7).second, finalGap("shuffled", 7).second);
  EXPECT_NE(finalGap("shuffled", 7).second, finalGap("shuffled", 8).second);
  EXPECT_NE(finalGap("forward", 7).second, finalGap("reverse", 7).second);
}

}  // namespace
}  // namespace tether

namespace tether {
namespace {

// The accumulate setting reaches every solver that shares RowUpdate.h: clamping each
// increment instead of the accumulated lambda changes the run (contacts push, never pull).
TEST(RowUpdate, AccumulateActsUnderEveryIterativeSolver) {
  auto finalPositions = [](const std::string& solver, bool accumulate) {
    Scene scene = testing::loadBuiltinScene("crate_bridge");
    auto& world = std::get<World<2>>(scene.world);
    auto settings = world.settings();
    settings.solver.type = solver;
    settings.solver.accumulate = accumulate;
    world.setSettings(settings);
    for (int i = 0; i < 120; ++i) world.step();
    std::vector<double> positions;
    for (const Body<2>& body : world.bodies()) positions.insert(positions.end(), {body.position.x(), body.position.y()});
    return positions;
  };
  for (const char* solver : {"gauss-seidel", "jacobi", "soft-step", "xpbd"}) {
    EXPECT_NE(finalPositions(solver, true), finalPositions(solver, false)) << solver;
  }
}

}  // namespace
}  // namespace tether
