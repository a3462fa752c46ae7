// A grab in the files a run writes, through the same writers `run --trace` and
// `--state-out` use: its rows are in the trace by name ("grab", rows 0 and 1, its bounds
// the impulse of the maximum force over a substep), it is in the state file's constraints
// (type "mouse") while its helper body is not in its bodies, and the state's resume part
// leaves it out, so resuming lets go of it and steps on as the saved world.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "physics/demos/Grab.h"
#include "sandbox/output/StateReader.h"
#include "sandbox/output/StateWriter.h"
#include "sandbox/output/TraceWriter.h"
#include "tests/support/TestWorlds.h"

namespace tether {
namespace {

// A chain of 4 links hanging from a pin, and a Grab for it.
struct GrabbedChain {
  World<2> world = testing::hangingChain<2>(4, 0.5, 1.0, testing::settingsWith<2>({0.0, -9.81}, 1.0 / 60.0, 3));
  Grab<2> grab{world};
};

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');) out.push_back(field);
  return out;
}

TEST(GrabOutput, TheTraceNamesItsRows) {
  GrabbedChain chain;
  World<2>& world = chain.world;
  Grab<2>* grab = &chain.grab;
  world.step();
  ASSERT_TRUE(grab->grab(world, 4, world.bodies()[4].position, 30.0, 5.0, 0.7));
  grab->moveTo(world, Eigen::Vector2d(2.0, -1.0));
  std::ostringstream csv;
  sandbox::TraceWriter<2> trace(csv, world, sandbox::TraceFilter{});
  world.setTraceSink(&trace);
  world.step();
  world.setTraceSink(nullptr);

  std::stringstream lines(csv.str());
  std::string header;
  std::getline(lines, header);
  const std::vector<std::string> columns = fields(header);
  auto column = [&](const std::string& name) { return size_t(std::find(columns.begin(), columns.end(), name) - columns.begin()); };
  int grabLines = 0, rowsSeen = 0;
  for (std::string line; std::getline(lines, line);) {
    const std::vector<std::string> f = fields(line);
    if (f[column("constraint")] != "grab") continue;
    ++grabLines;
    rowsSeen |= 1 << std::stoi(f[column("row")]);
    // The bound is the impulse of the maximum force over the substep, per row F / sqrt(2).
    EXPECT_NEAR(std::stod(f[column("upper")]), 30.0 / std::sqrt(2.0) / 60.0, 1e-12);
    EXPECT_NEAR(std::stod(f[column("lower")]), -30.0 / std::sqrt(2.0) / 60.0, 1e-12);
  }
  EXPECT_EQ(grabLines, 3 * 2);  // 3 iterations, 2 rows
  EXPECT_EQ(rowsSeen, 0b11);
}

TEST(GrabOutput, TheStateFileListsItAndItsResumeLeavesItOut) {
  GrabbedChain chain;
  World<2>& world = chain.world;
  Grab<2>* grab = &chain.grab;
  for (int s = 0; s < 5; ++s) world.step();
  ASSERT_TRUE(grab->grab(world, 2, world.bodies()[2].position, 30.0, 5.0, 0.7));
  grab->moveTo(world, Eigen::Vector2d(1.0, 0.0));
  for (int s = 0; s < 5; ++s) world.step();

  SceneInfo info;
  info.name = "grabbed chain";
  std::ostringstream out;
  sandbox::writeState(out, info, world);
  const nlohmann::json state = nlohmann::json::parse(out.str());
  const auto& constraints = state["constraints"];
  ASSERT_EQ(constraints.size(), 5u);  // the 4 rods and the grab
  EXPECT_EQ(constraints[4]["name"], "grab");
  EXPECT_EQ(constraints[4]["type"], "mouse");
  EXPECT_EQ(constraints[4]["impulse"].size(), 2u);
  for (const auto& body : state["bodies"]) EXPECT_NE(body["name"], Grab<2>::helperBodyName);
  EXPECT_EQ(state["bodies"].size(), 5u);
  EXPECT_EQ(state["resume"]["constraints"].size(), 4u);  // not the grab
  EXPECT_EQ(state["resume"]["bodies"].size(), 6u);       // the helper body too

  // Resumed from the file, the world lets go and steps on as a twin resumed the same way.
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "tether_grab_state.json";
  std::ofstream(path) << out.str();
  GrabbedChain twinChain;
  World<2>& twin = twinChain.world;
  sandbox::resumeFromState(path.string(), info, twin);
  sandbox::resumeFromState(path.string(), info, world);
  std::filesystem::remove(path);
  EXPECT_FALSE(grab->holding(world));
  EXPECT_EQ(world.stepCount(), 10);
  for (int s = 0; s < 10; ++s) {
    world.step();
    twin.step();
  }
  for (size_t b = 0; b < world.bodies().size(); ++b) EXPECT_EQ(world.bodies()[b].position, twin.bodies()[b].position);
}

}  // namespace
}  // namespace tether
