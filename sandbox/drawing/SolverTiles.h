#pragma once
// The same scene under two to four solvers side by side (`snapshot --compare a,b`,
// `run --frames/--video --compare a,b,c`): one world per solver, stepped together, each
// drawn in its own tile exactly as a single frame of the tile's size is drawn (its draw
// list through the off-screen renderer at the tile's size), labelled by its overlay
// (the solver's settings and max |C|). The tiles share one camera, one colour scale and
// one legend, taken from the framing passes of all the runs, so they compare at a glance.

#include <memory>
#include <string>
#include <vector>

#include "physics/scene/Scene.h"
#include "sandbox/commands/SimulationOptions.h"
#include "sandbox/drawing/FrameOptions.h"
#include "sandbox/drawing/FrameView.h"
#include "sandbox/drawing/OffscreenFrames.h"
#include "sandbox/render/Image.h"
#include "sandbox/render/PixelRect.h"

namespace tether::sandbox {

// Tiles of equal size with a thin gap between them, filling a width x height frame.
struct TileGrid {
  int columns = 1, rows = 1;
  int tileWidth = 0, tileHeight = 0;
  static constexpr int gap = 4;  // pixels between tiles
  // Where tile `index` goes (row by row, from the top left).
  render::PixelRect tile(int index) const;
};

// A scene's aspect, width over height of the bounds it is framed on (1 when there are
// none), kept within 1:10 and 10:1: what decides how tiles are placed.
float sceneAspect(const Eigen::AlignedBox3f& bounds);

// Two tiles side by side or one above the other, whichever shows a scene of this aspect
// (width over height) larger with the text's strips; three or four in two rows of two.
TileGrid tileGrid(int count, int width, int height, float sceneAspect, const render::TextNeeds& needs);

// The tiled frame: each image at its tile, the gaps and any tile left empty in the
// strips' colour.
render::Image composeTiles(const TileGrid& grid, const std::vector<render::Image>& tiles, int width, int height);

class SolverTiles {
 public:
  // Loads the scene once per solver (2 to 4 names). Throws CommandError.
  SolverTiles(const std::string& scene, const SimulationOptions& simulation, const std::vector<std::string>& solvers,
              const FrameSettings& settings);

  const SceneInfo& info() const { return scenes_.front().info; }
  double dt() const;
  long stepCount() const;
  // Each run's work, checked as a single run's is (checkRunWork).
  void checkWork(long steps, const char* overrideOption) const;

  // Frames every run over `steps` steps, sampled every `every` steps (frameRun), and
  // places the tiles. Before the first render().
  void frameRuns(long steps, long every);
  // Every world one step (stepChecked: a diverged run stops the command).
  void step();
  // The tiled frame of the worlds as they are now.
  render::Image render();

  // What every tile is drawn with: its size and look, the shared view, the grid.
  const FrameSettings& tileSettings() const { return tileSettings_; }
  const FrameView& view() const { return view_; }
  const TileGrid& grid() const { return grid_; }
  std::string rendererDescription() const { return frames_ ? frames_->rendererDescription() : std::string(); }
  // The time of the worlds (stepped together).
  double time() const;

 private:
  std::string sceneArgument_;
  SimulationOptions simulation_;
  std::vector<std::string> solvers_;
  std::vector<Scene> scenes_;
  FrameSettings settings_;      // the whole frame's
  FrameSettings tileSettings_;  // one tile's, with the runs' colour scale and legend
  TileGrid grid_;
  FrameView view_;
  std::unique_ptr<OffscreenFrames> frames_;  // at the tile's size
};

}  // namespace tether::sandbox
