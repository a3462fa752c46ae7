// Soft step's sweep order (SweepOrder.h over RowBlocks.h's blocks), against Box2D v3:
//   - in the colour order soft step is Box2D v3's solver: on P4 it follows Box2D v3 (built
//     from its repository, tests/data/box2d_v3_p4.txt, made by docs/box2d_v3_harness.cpp)
//     to within 1e-4 m every half second at 2 and 4 substeps
//   - every order rests on the same stretch, Box2D v3's at rest (0.419 m at 1 substep)
//   - the shuffled order repeats for a seed and resumes from a saved state exactly

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "physics/world/Measures.h"
#include "tests/support/SceneFiles.h"

namespace tether {
namespace {

const std::string p4 = std::string(TETHER_TEST_DATA_DIR) + "/p4_loaded_bridge.json";

// tests/data/box2d_v3_p4.txt: each line a key (substeps, or rest1) and its numbers.
std::map<std::string, std::vector<double>> box2dReference() {
  std::ifstream in(std::string(TETHER_TEST_DATA_DIR) + "/box2d_v3_p4.txt");
  std::map<std::string, std::vector<double>> lines;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string key;
    words >> key;
    for (double x; words >> x;) lines[key].push_back(x);
  }
  return lines;
}

World<2> p4World(const std::string& order, int iterations, int substeps, unsigned seed = 1) {
  Scene scene = testing::loadSceneFileWith(p4, [&](auto& settings) {
    settings.solver.type = "soft-step";
    settings.solver.order = choiceNamed(order, rowOrderNames).value();
    settings.solver.seed = seed;
    settings.solver.iterations = iterations;
    settings.solver.substeps = substeps;
  });
  return std::move(std::get<World<2>>(scene.world));
}

// Largest joint error every `every` steps for `steps` steps.
std::vector<double> errorsEvery(World<2>& world, int every, int steps) {
  std::vector<double> errors;
  for (int i = 1; i <= steps; ++i) {
    world.step();
    if (i % every == 0) errors.push_back(constraintErrors(world).max);
  }
  return errors;
}

// One iteration per substep is Box2D v3's soft step (one solve, one relax). The joints
// swing after the cold start (lambda 0 in the first step) by as much as 0.25 m at 2
// substeps; Tether in the colour order follows Box2D's path to round-off of Box2D's
// floats. In the forward order it takes another path (the order changes the path).
TEST(SoftStepOrder, ColourOrderFollowsBox2DV3OnTheLoadedBridge) {
  const auto reference = box2dReference();
  for (const std::string substeps : {"2", "4"}) {
    const std::vector<double>& box2d = reference.at(substeps);
    ASSERT_EQ(box2d.size(), 20u);
    World<2> colour = p4World("colour", 1, std::stoi(substeps));
    const std::vector<double> errors = errorsEvery(colour, 30, 600);
    double forwardGap = 0.0;
    World<2> forward = p4World("forward", 1, std::stoi(substeps));
    const std::vector<double> forwardErrors = errorsEvery(forward, 30, 600);
    for (size_t k = 0; k < box2d.size(); ++k) {
      EXPECT_NEAR(errors[k], box2d[k], 1e-4) << substeps << " substeps, t = " << 0.5 * double(k + 1) << " s";
      forwardGap = std::max(forwardGap, std::abs(forwardErrors[k] - box2d[k]));
    }
    EXPECT_GT(forwardGap, 1e-3) << substeps << " substeps: the forward order took Box2D's path too";
  }
}

// At rest every soft update is zero whatever the order: each order leaves P4 on the same
// stretch, and that is Box2D v3's own at rest (its 1-substep run at 120 s).
TEST(SoftStepOrder, EveryOrderRestsOnBox2DV3sStretch) {
  const double box2dRest = box2dReference().at("rest1").at(0);
  for (const char* order : {"forward", "reverse", "shuffled", "colour"}) {
    World<2> world = p4World(order, 32, 1);
    for (int i = 0; i < 1800; ++i) world.step();  // 30 s
    ASSERT_LT(kineticEnergy(world), 1e-2) << order;
    EXPECT_NEAR(constraintErrors(world).max, box2dRest, 2e-3 * box2dRest) << order;
  }
}

// The shuffled order draws a new permutation of the blocks every substep from its seed:
// the same seed, the same run; another seed, another; and a world restored from a state
// saved halfway goes on exactly as the run that was not interrupted.
TEST(SoftStepOrder, ShuffledRepeatsForASeedAndResumesExactly) {
  auto positions = [](const World<2>& world) {
    std::vector<double> out;
    for (const Body<2>& body : world.bodies()) out.insert(out.end(), {body.position.x(), body.position.y(), body.rotation});
    return out;
  };
  auto run = [&](unsigned seed) {
    World<2> world = p4World("shuffled", 2, 2, seed);
    for (int i = 0; i < 60; ++i) world.step();
    return positions(world);
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));
  World<2> forward = p4World("forward", 2, 2);
  for (int i = 0; i < 60; ++i) forward.step();
  EXPECT_NE(run(7), positions(forward));

  World<2> first = p4World("shuffled", 2, 2, 7);
  for (int i = 0; i < 30; ++i) first.step();
  const WorldState<2> half = first.saveState();
  World<2> second = p4World("shuffled", 2, 2, 7);
  second.restoreState(half);
  for (int i = 0; i < 30; ++i) second.step();
  EXPECT_EQ(positions(second), run(7));

  // A state saved before the shuffled order drew (none kept) restores as well.
  World<2> unshuffled = p4World("forward", 2, 2);
  EXPECT_NO_THROW(unshuffled.restoreState(unshuffled.saveState()));
}

}  // namespace
}  // namespace tether
