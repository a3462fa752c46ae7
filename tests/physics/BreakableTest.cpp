// Breakable constraints (BreakLimit.h) against the statics of a body at rest: a mass m
// hanging at rest from a rod carries m g through it, whatever the solver, because its
// velocity stays zero (the impulse of a step is m g dt); a link welded to a wall at its
// end carries m g through the point rows and m g r through the angle row (r: the arm
// from the weld to the link's centre). A limit just above the load holds; just below,
// the constraint breaks in the first step. Under every solver.

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <string>
#include <vector>

#include "physics/scene/SceneLoader.h"
#include "physics/solvers/SolverFactory.h"
#include "physics/world/Measures.h"

namespace tether {
namespace {

constexpr double g = 9.81;
constexpr double bobMass = 2.0;

// A 2 kg point bob at rest 1 m below a static pin on a rod that breaks above breakForce.
// AVBD's force is its dual variable, rebuilt each step from a decayed warm start (alpha
// gamma = 0.79): at 10 iterations it is 2 % under the load in the first step and over
// it in the next, so it takes 100 iterations to report the load to 1 %.
std::string hangingBob(const std::string& solver, double breakForce) {
  const std::string iterations = solver == "avbd" ? "100" : "10";
  return R"({ "name": "breakable bob", "dimension": 2, "gravity": [0, -9.81], "dt": 0.016666666666666666,
    "solver": { "type": ")" + solver + R"(", "iterations": )" + iterations + R"(, "substeps": 2 },
    "bodies": [
      { "name": "pin", "shape": { "type": "point" }, "position": [0, 0], "static": true },
      { "name": "bob", "shape": { "type": "point" }, "position": [0, -1], "mass": 2 } ],
    "constraints": [ { "type": "distance", "name": "rod", "a": "pin", "b": "bob", "length": 1,
                       "break_force": )" + std::to_string(breakForce) + R"( } ] })";
}

// A 0.5 x 0.1 m link of 1 kg welded at its left end to a wall: the weld's angle row
// carries m g r with r = 0.25 m; its point rows carry m g. Its three rows are coupled
// (the point rows act at an arm from the centre), so it takes Jacobi, whose rows do not
// see each other's work, many more iterations than 10 to carry the static load.
std::string weldedLink(const std::string& solver, double breakTorque) {
  return R"({ "name": "breakable weld", "dimension": 2, "gravity": [0, -9.81], "dt": 0.016666666666666666,
    "solver": { "type": ")" + solver + R"(", "iterations": 100, "substeps": 2 },
    "bodies": [
      { "name": "wall", "shape": { "type": "box", "half_extents": [0.2, 1] }, "position": [-0.2, 0], "static": true },
      { "name": "link", "shape": { "type": "box", "half_extents": [0.25, 0.05] }, "position": [0.25, 0], "mass": 1 } ],
    "constraints": [ { "type": "weld", "name": "weld", "a": "wall", "b": "link", "pivot": [0, 0],
                       "break_torque": )" + std::to_string(breakTorque) + R"( } ] })";
}

World<2>& worldOf(Scene& scene) { return std::get<World<2>>(scene.world); }

TEST(Breakable, HangingMassHoldsJustAboveItsWeightUnderEverySolver) {
  for (const std::string& solver : availableSolvers()) {
    Scene scene = loadScene(hangingBob(solver, 1.01 * bobMass * g), "bob.json");
    World<2>& world = worldOf(scene);
    for (int step = 0; step < 120; ++step) {
      world.step();
      ASSERT_FALSE(world.constraints()[0]->broken()) << solver << " broke at step " << step + 1;
      EXPECT_NEAR(world.constraintLoad(0).force, bobMass * g, 0.01 * bobMass * g) << solver << " step " << step + 1;
    }
    EXPECT_NEAR(world.bodies()[1].position.y(), -1.0, 1e-3) << solver;
  }
}

TEST(Breakable, HangingMassBreaksInTheFirstStepJustBelowItsWeightUnderEverySolver) {
  for (const std::string& solver : availableSolvers()) {
    const double limit = 0.99 * bobMass * g;
    Scene scene = loadScene(hangingBob(solver, limit), "bob.json");
    World<2>& world = worldOf(scene);
    world.step();
    ASSERT_TRUE(world.constraints()[0]->broken()) << solver;
    ASSERT_EQ(world.brokenInLastStep().size(), 1u) << solver;
    EXPECT_EQ(world.brokenInLastStep()[0].constraint, 0) << solver;
    EXPECT_GT(world.brokenInLastStep()[0].load.force, limit) << solver;
    EXPECT_NEAR(world.brokenInLastStep()[0].load.force, bobMass * g, 0.01 * bobMass * g) << solver;
    EXPECT_TRUE(world.rows().size() == 1) << solver << ": the rows of the step that broke it stay readable";
    // From the next step on it holds nothing: the bob falls freely, v changes by -g dt.
    const double v1 = world.bodies()[1].linearVelocity.y();
    world.step();
    EXPECT_TRUE(world.brokenInLastStep().empty()) << solver;
    EXPECT_TRUE(world.rows().empty()) << solver << ": a broken constraint has no rows";
    EXPECT_NEAR(world.bodies()[1].linearVelocity.y() - v1, -g * world.settings().dt, 1e-12) << solver;
    EXPECT_EQ(world.constraintLoad(0).force, 0.0) << solver;
    EXPECT_EQ(constraintErrors(world).max, 0.0) << solver << ": a broken constraint has no error";
  }
}

TEST(Breakable, WeldBreaksOnItsTorqueWithinOneStepAndNotBelow) {
  const double torque = 1.0 * g * 0.25;  // m g r
  for (const std::string& solver : availableSolvers()) {
    if (solver == "tutorial") continue;  // the course's loop has no angular rows (linear parts of J only)
    Scene holds = loadScene(weldedLink(solver, 1.02 * torque), "weld.json");
    Scene breaks = loadScene(weldedLink(solver, 0.98 * torque), "weld.json");
    worldOf(breaks).step();
    EXPECT_TRUE(worldOf(breaks).constraints()[0]->broken()) << solver;
    for (int step = 0; step < 60; ++step) {
      worldOf(holds).step();
      ASSERT_FALSE(worldOf(holds).constraints()[0]->broken()) << solver << " broke at step " << step + 1;
    }
    const JointLoad load = worldOf(holds).constraintLoad(0);
    EXPECT_NEAR(load.torque, torque, 0.02 * torque) << solver;
    EXPECT_NEAR(load.force, 1.0 * g, 0.02 * g) << solver;
  }
}

TEST(Breakable, RisingLoadBreaksInTheStepItPassesTheLimitAndNeverBelow) {
  // A force on the bob growing by 1 N per step: the rod carries m g + F(t), so the step
  // in which that passes the limit is known beforehand. It breaks there (or, for a
  // solver that lags the load, the step after), and no step before it carried more.
  for (const std::string& solver : availableSolvers()) {
    const double weight = bobMass * g, limit = weight + 20.5;
    Scene scene = loadScene(hangingBob(solver, limit), "bob.json");
    World<2>& world = worldOf(scene);
    long brokeAt = -1;
    for (long step = 1; step <= 40 && brokeAt < 0; ++step) {
      world.bodies()[1].force.y() = -double(step);  // pulls down: the rod carries weight + step
      world.step();
      if (world.constraints()[0]->broken()) {
        brokeAt = step;
        ASSERT_EQ(world.brokenInLastStep().size(), 1u) << solver;
        EXPECT_GT(world.brokenInLastStep()[0].load.force, limit) << solver;
      } else {
        EXPECT_LE(world.constraintLoad(0).force, limit) << solver << " step " << step;
      }
    }
    // weight + 20 N at step 20 holds, weight + 21 N at step 21 does not.
    EXPECT_GE(brokeAt, 21) << solver;
    EXPECT_LE(brokeAt, 22) << solver;
  }
}

class BreakRecorder final : public TraceSink {
 public:
  void record(const TracePoint&, const RowIterationRecord&) override {}
  void constraintBroke(const TracePoint& where, int constraintIndex) override {
    breaks.push_back({where.step, where.substep, where.iteration, constraintIndex});
  }
  struct Break {
    long step;
    int substep, iteration, constraint;
  };
  std::vector<Break> breaks;
};

TEST(Breakable, TheTraceHearsOfTheBreakOnce) {
  Scene scene = loadScene(hangingBob("gauss-seidel", 0.5 * bobMass * g), "bob.json");
  World<2>& world = worldOf(scene);
  BreakRecorder recorder;
  world.setTraceSink(&recorder);
  for (int i = 0; i < 3; ++i) world.step();
  ASSERT_EQ(recorder.breaks.size(), 1u);
  EXPECT_EQ(recorder.breaks[0].step, 1);
  EXPECT_EQ(recorder.breaks[0].substep, 1);  // the last of the two substeps
  EXPECT_EQ(recorder.breaks[0].iteration, 0);
  EXPECT_EQ(recorder.breaks[0].constraint, 0);
}

bool sameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

TEST(Breakable, BrokenStateIsSavedRestoredAndDeterministic) {
  // Saved before and after the break, restored into fresh worlds (and a broken world
  // restored to before the break), each steps on as the original run, bit for bit.
  const std::string text = hangingBob("gauss-seidel", 0.5 * bobMass * g);
  Scene original = loadScene(text, "bob.json");
  World<2>& run = worldOf(original);
  const WorldState<2> before = run.saveState();
  run.step();
  const WorldState<2> after = run.saveState();
  EXPECT_FALSE(before.constraints[0].broken);
  EXPECT_TRUE(after.constraints[0].broken);
  for (int i = 0; i < 10; ++i) run.step();

  Scene fresh = loadScene(text, "bob.json");
  worldOf(fresh).restoreState(after);
  EXPECT_TRUE(worldOf(fresh).constraints()[0]->broken());
  for (int i = 0; i < 10; ++i) worldOf(fresh).step();

  Scene rewound = loadScene(text, "bob.json");
  for (int i = 0; i < 5; ++i) worldOf(rewound).step();
  ASSERT_TRUE(worldOf(rewound).constraints()[0]->broken());
  worldOf(rewound).restoreState(before);
  EXPECT_FALSE(worldOf(rewound).constraints()[0]->broken());
  for (int i = 0; i < 11; ++i) worldOf(rewound).step();

  for (World<2>* other : {&worldOf(fresh), &worldOf(rewound)}) {
    EXPECT_TRUE(other->constraints()[0]->broken());
    for (int k = 0; k < 2; ++k) {
      EXPECT_TRUE(sameBits(other->bodies()[1].position[k], run.bodies()[1].position[k]));
      EXPECT_TRUE(sameBits(other->bodies()[1].linearVelocity[k], run.bodies()[1].linearVelocity[k]));
    }
  }
}

TEST(Breakable, UnbreakableByDefault) {
  Scene scene = loadScene(R"({ "dimension": 2, "gravity": [0, -9.81],
    "bodies": [ { "name": "pin", "shape": { "type": "point" }, "position": [0, 0], "static": true },
                { "name": "bob", "shape": { "type": "point" }, "position": [0, -1], "mass": 1000 } ],
    "constraints": [ { "type": "distance", "a": "pin", "b": "bob" } ] })", "heavy.json");
  World<2>& world = worldOf(scene);
  EXPECT_FALSE(world.constraints()[0]->breakLimit().breakable());
  for (int i = 0; i < 10; ++i) world.step();
  EXPECT_FALSE(world.constraints()[0]->broken());
}

}  // namespace
}  // namespace tether
