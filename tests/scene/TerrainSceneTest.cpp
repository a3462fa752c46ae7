// The "terrain" of a scene file: the loader asks its caller for the image by the name the
// file gives (physics reads no files), places the cells, and names the file, the field
// and what was expected for anything wrong; the built-in level decodes from its PNG.

#include <gtest/gtest.h>

#include "physics/collision/SegmentChain.h"
#include "physics/demos/NinjaRope.h"
#include "physics/terrain/Terrain.h"
#include "tests/support/SceneFiles.h"
#include "tests/support/TerrainPictures.h"

namespace tether {
namespace {

const char* const levelScene = R"({ "dimension": 2, "contacts": true,
  "terrain": { "image": "levels/ledge.png", "cell_size": 0.5, "origin": [-1, 2], "friction": 0.9 },
  "bodies": [ { "name": "worm", "shape": { "type": "circle", "radius": 0.3 }, "position": [0, 5], "mass": 1 } ],
  "ninja_rope": { "worm": "worm", "actions": [ { "time": 0.1, "do": "explode", "at": [-0.75, 2.75], "radius": 0.3 } ] } })";

// A resolver that knows one image, and says so for any other name.
ImageResolver oneImage(const std::string& name, const TerrainBitmap& image, std::vector<std::string>* asked = nullptr) {
  return [=](const std::string& wanted) {
    if (asked) asked->push_back(wanted);
    if (wanted != name) throw ImageUnavailable("cannot read '" + wanted + "': No such file or directory");
    return image;
  };
}

TerrainBitmap ledge() { return testing::bitmapFromPicture({"....", "##..", "####"}); }

TEST(TerrainScene, TheLoaderAsksForTheImageAndPlacesItsCells) {
  std::vector<std::string> asked;
  Scene scene = loadScene(levelScene, "level.json", oneImage("levels/ledge.png", ledge(), &asked));
  ASSERT_EQ(asked, std::vector<std::string>{"levels/ledge.png"});
  auto& world = std::get<World<2>>(scene.world);
  const Terrain* terrain = findTerrain(world);
  ASSERT_NE(terrain, nullptr);
  EXPECT_EQ(terrain->bitmap().cellSize, 0.5);
  EXPECT_EQ(terrain->bitmap().origin, Eigen::Vector2d(-1, 2));
  EXPECT_EQ(terrain->bitmap().solidCount(), 6);
  const Body<2>& ground = world.bodies()[size_t(terrain->body())];
  EXPECT_EQ(ground.name, "terrain");
  EXPECT_TRUE(ground.isStatic());
  EXPECT_EQ(ground.friction, 0.9);
  EXPECT_EQ(ground.position, Eigen::Vector2d(-1, 2));
  ASSERT_EQ(ground.shape.type, ShapeType::Chain);
  // The ledge's outline in metres, from the body's corner: 4 cells of 0.5 m wide.
  EXPECT_EQ(ground.shape.chain->low, Eigen::Vector2d(0, 0));
  EXPECT_EQ(ground.shape.chain->high, Eigen::Vector2d(2, 1));
  // The timeline's explosion at the cell (0, 1) (centre (-0.75, 2.75) in the world).
  for (int step = 0; step < 10; ++step) world.step();
  EXPECT_EQ(terrain->bitmap().solidCount(), 5);
  EXPECT_FALSE(terrain->bitmap().isSolid(0, 1));
}

SceneError errorFrom(const std::string& text, const ImageResolver& images) {
  try {
    loadScene(text, "level.json", images);
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for: " << text;
  return SceneError("", "", "");
}

std::string withTerrain(const std::string& terrain, const std::string& rest = "") {
  return R"({ "dimension": 2, "terrain": )" + terrain +
         R"(, "bodies": [ { "name": "worm", "shape": { "type": "circle", "radius": 0.3 }, "position": [0, 5], "mass": 1 } ])" +
         rest + "}";
}

TEST(TerrainScene, EveryProblemNamesTheFileTheFieldAndWhatWasExpected) {
  const ImageResolver images = oneImage("ledge.png", ledge());
  const struct {
    std::string text;
    const char* message;
  } cases[] = {
      {withTerrain(R"({ "image": "missing.png", "cell_size": 1 })"),
       "level.json: terrain.image: expected a PNG image (opaque pixels are ground), got \"missing.png\": cannot read "
       "'missing.png': No such file or directory"},
      {withTerrain(R"({ "cell_size": 1 })"),
       "level.json: terrain.image: missing; expected the level's PNG file, relative to the scene file"},
      {withTerrain(R"({ "image": "ledge.png" })"),
       "level.json: terrain.cell_size: missing; expected the width of a pixel in metres (a positive number)"},
      {withTerrain(R"({ "image": "ledge.png", "cell_size": 0 })"),
       "level.json: terrain.cell_size: expected a positive number, got 0"},
      {withTerrain(R"({ "image": "ledge.png", "cell_size": 1, "origin": [0] })"),
       "level.json: terrain.origin: expected an array of 2 numbers (dimension is 2), got [0]"},
      {withTerrain(R"({ "image": "ledge.png", "cell_size": 1, "simplify": -1 })"),
       "level.json: terrain.simplify: expected a number >= 0, got -1"},
      {withTerrain(R"({ "image": "ledge.png", "cell_size": 1, "colour": "brown" })"),
       "level.json: terrain.colour: unknown field (check the spelling)"},
      {withTerrain(R"("ledge.png")"), "level.json: terrain: expected a JSON object {...}, got \"ledge.png\""},
      {R"({ "dimension": 3, "terrain": { "image": "ledge.png", "cell_size": 1 }, "bodies": [] })",
       "level.json: terrain: the terrain is 2D only (a level image traced into an outline); this scene has dimension 3"},
      {withTerrain(R"({ "image": "ledge.png", "cell_size": 1 })",
                   R"(, "ninja_rope": { "worm": "worm", "actions": [ { "time": 1, "do": "explode", "radius": 1 } ] })"),
       "level.json: ninja_rope.actions[0].at: missing; expected the crater's centre [x, y]"},
      {withTerrain(R"({ "image": "ledge.png", "cell_size": 1 })",
                   R"(, "ninja_rope": { "worm": "worm", "actions": [ { "time": 1, "do": "explode", "at": [0, 1], "radius": -1 } ] })"),
       "level.json: ninja_rope.actions[0].radius: expected a positive number, got -1"},
  };
  for (const auto& c : cases) EXPECT_STREQ(errorFrom(c.text, images).what(), c.message);
  // A body cannot take the terrain's name.
  const std::string clash = R"({ "dimension": 2, "terrain": { "image": "ledge.png", "cell_size": 1 }, "bodies": [
      { "name": "terrain", "shape": { "type": "circle", "radius": 0.3 }, "position": [0, 5], "mass": 1 } ] })";
  EXPECT_EQ(errorFrom(clash, images).field(), "bodies[0].name");
  // Without a resolver (a caller that reads no images), a terrain is an error too.
  EXPECT_EQ(errorFrom(withTerrain(R"({ "image": "ledge.png", "cell_size": 1 })"), {}).field(), "terrain.image");
  // An image with no ground, or no air.
  const TerrainBitmap empty = testing::bitmapFromPicture({"...."});
  const TerrainBitmap full = testing::bitmapFromPicture({"####"});
  EXPECT_STREQ(errorFrom(withTerrain(R"({ "image": "ledge.png", "cell_size": 1 })"), oneImage("ledge.png", empty)).what(),
               "level.json: terrain.image: expected opaque pixels for the ground, got \"ledge.png\" with none");
  EXPECT_STREQ(errorFrom(withTerrain(R"({ "image": "ledge.png", "cell_size": 1 })"), oneImage("ledge.png", full)).what(),
               "level.json: terrain.image: expected transparent pixels for the air, got \"ledge.png\" with every pixel opaque");
}

// The built-in level, decoded from assets/levels/cavern.png by the sandbox's reader:
// its size, a row of ground along the bottom, air in the middle, and the image's top row
// at the level's top.
TEST(TerrainScene, TheBuiltInLevelDecodesFromItsPng) {
  const TerrainBitmap image = sandbox::readLevelImage(std::string(TETHER_ASSET_DIR) + "/levels/cavern.png");
  EXPECT_EQ(image.width, 400);
  EXPECT_EQ(image.height, 225);
  for (int i = 0; i < image.width; ++i) EXPECT_TRUE(image.isSolid(i, 0)) << i;  // ground along the bottom
  EXPECT_FALSE(image.isSolid(200, 80));   // the cavern
  EXPECT_TRUE(image.isSolid(100, 224));   // the ceiling at the top
  Scene scene = testing::loadBuiltinScene("ninja_rope_terrain");
  const auto& world = std::get<World<2>>(scene.world);
  ASSERT_NE(findTerrain(world), nullptr);
  EXPECT_EQ(findTerrain(world)->bitmap().solid, image.solid);
  EXPECT_NE(findNinjaRope(world), nullptr);
  EXPECT_THROW(sandbox::readLevelImage(std::string(TETHER_ASSET_DIR) + "/scenes/ninja_rope.json"), ImageUnavailable);
  EXPECT_THROW(sandbox::readLevelImage(std::string(TETHER_ASSET_DIR) + "/levels/no_such_level.png"), ImageUnavailable);
}

}  // namespace
}  // namespace tether
