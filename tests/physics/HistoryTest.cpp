// The history (WorldHistory) against the run it kept: restore any kept step, step on to
// the end, and the world is the original run's, bit for bit (every body's pose, velocity
// and force, every constraint's and contact's impulses, what controllers and the solver
// keep), in a scene with contacts (Newton's cradle), with a controller (the ninja rope,
// and on terrain, where a restore carves the craters again), and a 3D joint (the door).
// The memory budget keeps the newest steps and drops the oldest.

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <string>

#include "physics/demos/Grab.h"
#include "physics/world/WorldHistory.h"
#include "tests/support/SceneFiles.h"
#include "tests/support/TestWorlds.h"

namespace tether {
namespace {

// Where two states differ, bit for bit ("" when they do not).
class StateComparison {
 public:
  std::string difference;

  void number(const std::string& what, double a, double b) {
    if (difference.empty() && std::bit_cast<std::uint64_t>(a) != std::bit_cast<std::uint64_t>(b)) {
      char text[160];
      std::snprintf(text, sizeof text, "%s: %.17g against %.17g", what.c_str(), a, b);
      difference = text;
    }
  }
  template <typename Matrix>
  void numbers(const std::string& what, const Matrix& a, const Matrix& b) {
    for (int k = 0; k < int(a.size()); ++k) number(what + "[" + std::to_string(k) + "]", a.data()[k], b.data()[k]);
  }
  void numbers(const std::string& what, double a, double b) { number(what, a, b); }
  void numbers(const std::string& what, const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
    numbers(what, a.coeffs(), b.coeffs());
  }
  template <typename T, size_t N>
  void numbers(const std::string& what, const std::array<T, N>& a, const std::array<T, N>& b) {
    for (size_t k = 0; k < N; ++k) number(what + "[" + std::to_string(k) + "]", a[k], b[k]);
  }
  void numbers(const std::string& what, const std::vector<double>& a, const std::vector<double>& b) {
    count(what + " size", a.size(), b.size());
    for (size_t k = 0; k < std::min(a.size(), b.size()); ++k) number(what + "[" + std::to_string(k) + "]", a[k], b[k]);
  }
  void count(const std::string& what, size_t a, size_t b) {
    if (difference.empty() && a != b) difference = what + ": " + std::to_string(a) + " against " + std::to_string(b);
  }
};

template <int D>
std::string stateDifference(const WorldState<D>& a, const WorldState<D>& b) {
  StateComparison compare;
  compare.count("step", size_t(a.stepCount), size_t(b.stepCount));
  compare.count("bodies", a.bodies.size(), b.bodies.size());
  for (size_t i = 0; i < std::min(a.bodies.size(), b.bodies.size()); ++i) {
    const std::string body = "body " + std::to_string(i);
    compare.numbers(body + " position", a.bodies[i].position, b.bodies[i].position);
    compare.numbers(body + " rotation", a.bodies[i].rotation, b.bodies[i].rotation);
    compare.numbers(body + " velocity", a.bodies[i].linearVelocity, b.bodies[i].linearVelocity);
    compare.numbers(body + " angular velocity", a.bodies[i].angularVelocity, b.bodies[i].angularVelocity);
    compare.numbers(body + " force", a.bodies[i].force, b.bodies[i].force);
    compare.numbers(body + " torque", a.bodies[i].torque, b.bodies[i].torque);
  }
  compare.count("constraints", a.constraints.size(), b.constraints.size());
  for (size_t i = 0; i < std::min(a.constraints.size(), b.constraints.size()); ++i) {
    const std::string c = "constraint " + std::to_string(i);
    compare.numbers(c + " warm start", a.constraints[i].warmStart, b.constraints[i].warmStart);
    compare.numbers(c + " last step", a.constraints[i].lastStep, b.constraints[i].lastStep);
    compare.numbers(c + " own", a.constraints[i].own, b.constraints[i].own);
  }
  compare.count("contacts", a.contacts.size(), b.contacts.size());
  for (size_t i = 0; i < std::min(a.contacts.size(), b.contacts.size()); ++i) {
    const std::string c = "contact " + std::to_string(i);
    compare.count(c + " bodies", size_t(a.contacts[i].bodyA * 100000 + a.contacts[i].bodyB),
                  size_t(b.contacts[i].bodyA * 100000 + b.contacts[i].bodyB));
    compare.numbers(c + " anchor a", a.contacts[i].anchorA, b.contacts[i].anchorA);
    compare.numbers(c + " normal", a.contacts[i].normal, b.contacts[i].normal);
    compare.numbers(c + " warm start", a.contacts[i].warmStart, b.contacts[i].warmStart);
    compare.numbers(c + " last step", a.contacts[i].lastStep, b.contacts[i].lastStep);
  }
  compare.count("controllers", a.controllers.size(), b.controllers.size());
  for (size_t i = 0; i < std::min(a.controllers.size(), b.controllers.size()); ++i) {
    compare.numbers("controller " + std::to_string(i), a.controllers[i], b.controllers[i]);
  }
  compare.numbers("solver", a.solver, b.solver);
  return compare.difference;
}

// Runs the scene for `steps` steps recording each, then replays from several kept steps
// (in the world that ran, and in a fresh world of the same scene) and compares the end.
template <int D>
void replaysBitIdentically(const std::string& id, long steps) {
  Scene scene = testing::loadBuiltinScene(id);
  World<D>& world = std::get<World<D>>(scene.world);
  WorldHistory<D> history;
  history.record(world);
  for (long s = 0; s < steps; ++s) {
    world.step();
    history.record(world);
  }
  const WorldState<D> original = world.saveState();
  ASSERT_EQ(history.oldestStep(), 0);
  ASSERT_EQ(history.newestStep(), steps);
  ASSERT_EQ(history.size(), size_t(steps) + 1);

  for (long from : {steps - 1, 2 * steps / 3, steps / 3, 1L, 0L}) {
    history.restore(world, from);
    EXPECT_EQ(world.stepCount(), from);
    for (long s = from; s < steps; ++s) world.step();
    EXPECT_EQ(stateDifference(world.saveState(), original), "") << id << ": replayed from step " << from;
  }
  // The replays recorded nothing: the history still holds the whole run. Into a fresh
  // world of the same scene:
  Scene fresh = testing::loadBuiltinScene(id);
  World<D>& other = std::get<World<D>>(fresh.world);
  history.restore(other, steps / 2);
  for (long s = steps / 2; s < steps; ++s) other.step();
  EXPECT_EQ(stateDifference(other.saveState(), original), "") << id << ": a fresh world from step " << steps / 2;
  std::printf("history: %s, %ld steps kept in %zu bytes (%zu per step); replays to step %ld from steps %ld, %ld, %ld, "
              "1 and 0 (and into a fresh world from %ld) bit-identical\n",
              id.c_str(), steps + 1, history.bytes(), history.bytes() / history.size(), steps, steps - 1, 2 * steps / 3,
              steps / 3, steps / 2);
}

TEST(History, ReplayIsBitIdenticalWithContacts) { replaysBitIdentically<3>("newtons_cradle", 240); }
TEST(History, ReplayIsBitIdenticalWithAController) { replaysBitIdentically<2>("ninja_rope", 420); }
TEST(History, ReplayIsBitIdenticalOnTerrainAcrossACrater) { replaysBitIdentically<2>("ninja_rope_terrain", 480); }
TEST(History, ReplayIsBitIdenticalIn3DWithJointLimits) { replaysBitIdentically<3>("door", 240); }

// Restoring a step puts its settings back too: a run whose solver changed half-way
// replays from before the change under the solver it had then, bit for bit.
TEST(History, RestoresTheSettingsAStepRanWith) {
  Scene scene = testing::loadBuiltinScene("hanging_chain");
  World<2>& world = std::get<World<2>>(scene.world);
  WorldHistory<2> history;
  history.record(world);
  for (int s = 0; s < 60; ++s) {
    if (s == 30) {
      auto settings = world.settings();
      settings.solver.type = "xpbd";
      settings.solver.substeps = 4;
      world.setSettings(settings);
    }
    world.step();
    history.record(world);
  }
  const WorldState<2> original = world.saveState();
  history.restore(world, 10);
  EXPECT_EQ(world.settings().solver.type, "gauss-seidel");
  for (int s = 10; s < 30; ++s) world.step();
  auto settings = world.settings();
  settings.solver.type = "xpbd";
  settings.solver.substeps = 4;
  world.setSettings(settings);
  for (int s = 30; s < 60; ++s) world.step();
  EXPECT_EQ(stateDifference(world.saveState(), original), "");
  history.restore(world, 45);
  EXPECT_EQ(world.settings().solver.type, "xpbd");
}

// A restore lets go of a grab (it is not part of the state); the replay is the run.
TEST(History, ARestoreLetsGoOfAGrab) {
  Scene scene = testing::loadBuiltinScene("newtons_cradle");
  World<3>& world = std::get<World<3>>(scene.world);
  Grab<3> grab(world);  // before the first record: its helper body is in every state
  WorldHistory<3> history;
  history.record(world);
  for (int s = 0; s < 60; ++s) {
    world.step();
    history.record(world);
  }
  const WorldState<3> original = world.saveState();
  history.restore(world, 20);
  const int ball = world.findBody("ball1");
  ASSERT_GE(ball, 0);
  ASSERT_TRUE(grab.grab(world, ball, world.bodies()[size_t(ball)].position, 50.0, 5.0, 0.7));
  grab.moveTo(world, world.bodies()[size_t(ball)].position + Eigen::Vector3d(-0.3, 0.2, 0.0));
  for (int s = 0; s < 10; ++s) world.step();  // dragged (not recorded)
  history.restore(world, 20);
  EXPECT_FALSE(grab.holding(world));
  for (int s = 20; s < 60; ++s) world.step();
  EXPECT_EQ(stateDifference(world.saveState(), original), "");
}

// The budget: the newest steps that fit, the oldest dropped; a bigger world keeps fewer.
TEST(History, TheBudgetKeepsTheNewestStepsAndDropsTheOldest) {
  auto settings = testing::settingsWith<2>({0.0, -9.81}, 1.0 / 60.0, 8);
  World<2> pendulum = testing::hangingChain<2>(1, 1.0, 1.0, settings);
  World<2> chain = testing::hangingChain<2>(10'000, 0.1, 1.0, settings);
  WorldHistory<2> probe;
  probe.record(chain);
  const size_t chainStep = probe.bytes();
  probe.clear();
  probe.record(pendulum);
  const size_t pendulumStep = probe.bytes();
  // Per body and per constraint, the estimate counts at least the numbers they keep.
  EXPECT_GT(chainStep, 10'000 * (sizeof(BodyState<2>) + sizeof(ConstraintState)));

  const size_t budget = 40 * chainStep;
  WorldHistory<2> chainHistory(budget), pendulumHistory(budget);
  for (int s = 0; s < 100; ++s) {
    chain.step();
    pendulum.step();
    chainHistory.record(chain);
    pendulumHistory.record(pendulum);
    ASSERT_LE(chainHistory.bytes(), budget);
  }
  EXPECT_EQ(chainHistory.newestStep(), 100);
  EXPECT_EQ(chainHistory.size(), 40u);  // every state of the chain is the same size
  EXPECT_EQ(chainHistory.oldestStep(), 61);
  EXPECT_FALSE(chainHistory.contains(60));
  EXPECT_TRUE(chainHistory.contains(61));
  EXPECT_THROW(chainHistory.restore(chain, 60), std::out_of_range);
  EXPECT_EQ(pendulumHistory.size(), 100u);  // a pendulum's 100 steps fit in far less
  std::printf("history budget %zu bytes: 10,000-link chain %zu bytes a step, %zu steps kept (61 to 100); "
              "pendulum %zu bytes a step, all 100 kept (it would keep %zu)\n",
              budget, chainStep, chainHistory.size(), pendulumStep, budget / pendulumStep);
  // With the default 256 MB:
  std::printf("history default budget 256 MB: the 10,000-link chain keeps %zu steps, the pendulum %zu\n",
              WorldHistory<2>::defaultBudgetBytes / chainStep, WorldHistory<2>::defaultBudgetBytes / pendulumStep);

  // A budget smaller than one step still keeps the newest step.
  chainHistory.setBudget(1);
  EXPECT_EQ(chainHistory.size(), 1u);
  EXPECT_EQ(chainHistory.oldestStep(), 100);
}

// After a restore, stepping on and recording replaces what came after: one timeline.
TEST(History, RecordingAfterARestoreReplacesTheStepsAfterIt) {
  World<2> world = testing::hangingChain<2>(5, 0.5, 1.0, testing::settingsWith<2>({0.0, -9.81}, 1.0 / 60.0, 8));
  WorldHistory<2> history;
  history.record(world);
  for (int s = 0; s < 20; ++s) {
    world.step();
    history.record(world);
  }
  history.restore(world, 5);
  world.bodies()[1].linearVelocity.x() += 1.0;  // a different future
  world.step();
  history.record(world);
  EXPECT_EQ(history.newestStep(), 6);
  EXPECT_EQ(history.size(), 7u);
  world.advancePhase();
  EXPECT_THROW(history.record(world), std::logic_error);
  EXPECT_THROW(history.restore(world, 3), std::logic_error);
}

}  // namespace
}  // namespace tether
