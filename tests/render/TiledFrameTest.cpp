// Side by side: the same scene under two to four solvers, in tiles stepped together. Each
// tile of a tiled frame is, pixel for pixel, the single-solver frame of the same step
// drawn at the tile's size with the same view and label.

#include <gtest/gtest.h>

#include "sandbox/drawing/OffscreenFrames.h"
#include "sandbox/drawing/SolverTiles.h"

namespace {

using namespace tether;
using namespace tether::sandbox;

// The pixels of a rectangle of an image.
render::Image crop(const render::Image& image, const render::PixelRect& rect) {
  render::Image part;
  part.width = int(rect.width());
  part.height = int(rect.height());
  for (int y = int(rect.top); y < int(rect.bottom); ++y) {
    const auto row = image.rgba.begin() + long((size_t(y) * size_t(image.width) + size_t(rect.left)) * 4);
    part.rgba.insert(part.rgba.end(), row, row + long(part.width) * 4);
  }
  return part;
}

struct Tiled {
  render::Image frame;
  FrameSettings tileSettings;
  FrameView view;
  TileGrid grid;
};

Tiled tiledFrame(const std::string& scene, const std::vector<std::string>& solvers, long steps, int width, int height) {
  FrameSettings settings;
  settings.width = width;
  settings.height = height;
  SolverTiles tiles(scene, SimulationOptions{}, solvers, settings);
  tiles.frameRuns(framingSteps(SimulationOptions{}, tiles.info(), tiles.dt(), steps), 1);
  for (long i = 0; i < steps; ++i) tiles.step();
  EXPECT_EQ(tiles.stepCount(), steps);
  return {tiles.render(), tiles.tileSettings(), tiles.view(), tiles.grid()};
}

void expectTilesAreSingleFrames(const std::string& scene, const std::vector<std::string>& solvers, long steps,
                                int columns, int rows) {
  // The tiles' renderer is gone before the single frames' starts (one at a time).
  const Tiled tiled = tiledFrame(scene, solvers, steps, 1280, 720);
  EXPECT_EQ(tiled.frame.width, 1280);
  EXPECT_EQ(tiled.frame.height, 720);
  if (columns > 0) {
    EXPECT_EQ(tiled.grid.columns, columns) << scene;
  }
  if (rows > 0) {
    EXPECT_EQ(tiled.grid.rows, rows) << scene;
  }
  EXPECT_TRUE(tiled.tileSettings.draw.overlay) << "each tile is labelled";
  OffscreenFrames frames(tiled.tileSettings);
  for (size_t i = 0; i < solvers.size(); ++i) {
    SimulationOptions options;
    options.solver = solvers[i];
    Scene single = loadSceneWithOptions(scene, options);
    const render::Image alone = std::visit(
        [&](auto& world) {
          for (long k = 0; k < steps; ++k) world.step();
          return frames.render(buildDrawList(world, tiled.tileSettings.draw), tiled.view);
        },
        single.world);
    const render::Image tile = crop(tiled.frame, tiled.grid.tile(int(i)));
    ASSERT_EQ(tile.width, alone.width);
    ASSERT_EQ(tile.height, alone.height);
    const render::ImageDifference d = render::compareImages(tile, alone);
    EXPECT_TRUE(d.identical()) << scene << ", " << solvers[i] << ": the tile differs from the single frame (max "
                               << d.maxChannelDifference << ", " << 100 * d.fractionOfPixelsOff << " % of pixels)";
    EXPECT_FALSE(render::describeContent(tile).looksEmpty()) << solvers[i];
  }
  // The solvers differ, and so do their tiles.
  EXPECT_FALSE(crop(tiled.frame, tiled.grid.tile(0)).rgba == crop(tiled.frame, tiled.grid.tile(1)).rgba);
}

TEST(TiledFrame, EachTileIsTheSingleSolverFrameOfTheSameStep2D) {
  expectTilesAreSingleFrames("crate_bridge", {"gauss-seidel", "xpbd", "direct"}, 150, 2, 2);
}

TEST(TiledFrame, EachTileIsTheSingleSolverFrameOfTheSameStep3D) {
  expectTilesAreSingleFrames("newtons_cradle", {"gauss-seidel", "soft-step"}, 45, -1, -1);
}

TEST(TiledFrame, TilesShareOneColourScale) {
  const std::vector<std::string> solvers = {"gauss-seidel", "direct"};
  const Tiled tiled = tiledFrame("hanging_rope", solvers, 60, 1280, 720);
  // The scale is the largest |C| of either run: Gauss-Seidel's (it blows up), far above
  // the direct solver's.
  std::vector<double> largest;
  for (const std::string& solver : solvers) {
    SimulationOptions options;
    options.solver = solver;
    const Scene scene = loadSceneWithOptions("hanging_rope", options);
    const double dt = std::visit([](const auto& world) { return world.settings().dt; }, scene.world);
    largest.push_back(frameRun("hanging_rope", options, framingSteps(options, scene.info, dt, 60), 1, tiled.tileSettings.draw)
                          .largestError);
  }
  EXPECT_EQ(tiled.tileSettings.draw.errorScale, largest[0]);
  EXPECT_GT(largest[0], 1000.0 * largest[1]);
}

TEST(TiledFrame, TwoToFourTilesFillTheFrame) {
  const render::TextNeeds needs{4, true, 0};
  for (int count = 2; count <= 4; ++count) {
    const TileGrid grid = tileGrid(count, 1280, 720, 1.5f, needs);
    for (int i = 0; i < count; ++i) {
      const render::PixelRect tile = grid.tile(i);
      EXPECT_TRUE((render::PixelRect{0, 0, 1280, 720}.contains(tile))) << count << " tiles, tile " << i;
      for (int j = 0; j < i; ++j) EXPECT_FALSE(tile.intersects(grid.tile(j))) << count << " tiles, " << i << " and " << j;
    }
  }
  EXPECT_EQ(tileGrid(2, 1280, 720, 6.0f, needs).rows, 2);     // a wide scene: one above the other
  EXPECT_EQ(tileGrid(2, 1280, 720, 0.5f, needs).columns, 2);  // a tall one: side by side
}

}  // namespace
