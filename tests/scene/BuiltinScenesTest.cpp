// The built-in scenes load, run, and carry the numbers they claim to.

#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "physics/constraints/DistanceConstraint.h"
#include "tests/support/SceneFiles.h"

namespace tether {
namespace {

TEST(BuiltinScenes, EveryBuiltinSceneLoadsAndRunsFinite) {
  int scenes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(TETHER_ASSET_DIR) + "/scenes")) {
    if (entry.path().extension() != ".json") continue;
    const std::string path = entry.path().string();
    Scene scene = testing::loadSceneFile(path);
    std::visit(
        [&](auto& world) {
          for (int i = 0; i < 120; ++i) world.step();
          EXPECT_TRUE(world.isFinite()) << path;
        },
        scene.world);
    ++scenes;
  }
  EXPECT_GE(scenes, 6);
}

TEST(BuiltinScenes, SeedRopeBridgeHasTheTutorialsNumbers) {
  // BridgeConstraintTest: cubeSize 8, invCubeMass 5, numLinks 10, maxDistance 30,
  // cubeDistance 20, startPos (500, 500, 500), the far end at (numLinks + 2) * 20.
  const Scene scene = testing::loadBuiltinScene("seed_rope_bridge");
  const World<3>& world = std::get<World<3>>(scene.world);
  const auto bodies = world.bodies();
  ASSERT_EQ(bodies.size(), 12u);
  const Eigen::Vector3d start(500, 500, 500);
  EXPECT_EQ(bodies[world.findBody("start")].position, start);
  EXPECT_EQ(bodies[world.findBody("end")].position, start + Eigen::Vector3d(12 * 20, 0, 0));
  EXPECT_TRUE(bodies[world.findBody("start")].isStatic());
  EXPECT_TRUE(bodies[world.findBody("end")].isStatic());
  for (int i = 0; i < 10; ++i) {
    const Body<3>& link = bodies[world.findBody("link" + std::to_string(i + 1))];
    EXPECT_EQ(link.position, start + Eigen::Vector3d((i + 1) * 20, 0, 0));
    EXPECT_EQ(link.inverseMass, 5.0);
    EXPECT_EQ(link.shape.halfExtents, Eigen::Vector3d(8, 8, 8));
  }
  ASSERT_EQ(world.constraints().size(), 11u);
  for (const auto& constraint : world.constraints()) {
    EXPECT_EQ(dynamic_cast<const DistanceConstraint<3>&>(*constraint).length(), 30.0);
  }
  EXPECT_EQ(world.settings().solver.iterations, 10);
}

}  // namespace
}  // namespace tether

namespace tether {
namespace {

TEST(BuiltinScenes, ReadmeSceneExampleLoads) {
  // The example scene in the README's "Scene files in brief" must stay a valid scene.
  const std::string readme = testing::readFile(std::string(TETHER_ASSET_DIR) + "/../README.md");
  const std::string open = "```json\n";
  const size_t start = readme.find(open, readme.find("## Scene files in brief"));
  ASSERT_NE(start, std::string::npos);
  const size_t end = readme.find("```", start + open.size());
  const Scene scene = loadScene(readme.substr(start + open.size(), end - start - open.size()), "README.md");
  const World<2>& world = std::get<World<2>>(scene.world);
  EXPECT_EQ(world.bodies().size(), 3u);
  EXPECT_EQ(world.constraints().size(), 3u);
}

// The ninja rope timeline shown in the README's Demos section: put in place of the
// built-in scene's own, it must load and its actions must run.
TEST(BuiltinScenes, ReadmeNinjaRopeTimelineLoads) {
  const std::string readme = testing::readFile(std::string(TETHER_ASSET_DIR) + "/../README.md");
  const std::string open = "```json\n\"ninja_rope\": {";
  const size_t start = readme.find(open);
  ASSERT_NE(start, std::string::npos);
  const size_t end = readme.find("```", start + open.size());
  const std::string fragment = readme.substr(start + 8, end - start - 8);  // after "```json\n"
  std::string scene = testing::readFile(testing::builtinScenePath("ninja_rope"));
  const size_t from = scene.find("\"ninja_rope\": {");
  ASSERT_NE(from, std::string::npos);
  scene = scene.substr(0, from) + fragment + "\n}\n";  // ninja_rope is the scene's last field
  Scene loaded = loadScene(scene, "README.md (ninja rope timeline)");
  auto& world = std::get<World<2>>(loaded.world);
  for (int step = 0; step < 120; ++step) world.step();
  EXPECT_TRUE(world.isFinite());
}

// The terrain level's fields shown in the README's Demos section are the built-in
// scene's own, value for value.
TEST(BuiltinScenes, ReadmeTerrainLevelIsTheBuiltInScenes) {
  const std::string readme = testing::readFile(std::string(TETHER_ASSET_DIR) + "/../README.md");
  const std::string open = "```json\n\"terrain\": {";
  const size_t start = readme.find(open);
  ASSERT_NE(start, std::string::npos);
  const size_t end = readme.find("```", start + open.size());
  const auto shown = nlohmann::json::parse("{" + readme.substr(start + 8, end - start - 8) + "}");
  const auto scene = nlohmann::json::parse(testing::readFile(testing::builtinScenePath("ninja_rope_terrain")));
  EXPECT_EQ(shown.at("terrain"), scene.at("terrain"));
  EXPECT_EQ(shown.at("ninja_rope"), scene.at("ninja_rope"));
}

}  // namespace
}  // namespace tether
