#include "sandbox/drawing/SolverTiles.h"

#include <algorithm>
#include <cstring>

#include "sandbox/commands/CommandError.h"
#include "sandbox/commands/Interruption.h"

namespace tether::sandbox {

namespace {

// The gaps between tiles, and a tile no solver fills.
constexpr std::uint8_t gapShade = 120, emptyShade = 255;

// A frame `columns` x `rows` tiles of equal size with gaps between them.
TileGrid gridOf(int columns, int rows, int width, int height) {
  TileGrid grid;
  grid.columns = columns;
  grid.rows = rows;
  grid.tileWidth = std::max(16, (width - (columns - 1) * TileGrid::gap) / columns);
  grid.tileHeight = std::max(16, (height - (rows - 1) * TileGrid::gap) / rows);
  return grid;
}

// How large a scene of this aspect is drawn in a tile: pixels per unit of its height.
float sceneScale(const TileGrid& grid, float sceneAspect, const render::TextNeeds& needs) {
  const render::PixelRect region = render::layoutFrame(grid.tileWidth, grid.tileHeight, needs).scene;
  return std::min(region.width() / sceneAspect, region.height());
}

}  // namespace

render::PixelRect TileGrid::tile(int index) const {
  const int column = index % columns, row = index / columns;
  const float left = float(column * (tileWidth + gap)), top = float(row * (tileHeight + gap));
  return {left, top, left + float(tileWidth), top + float(tileHeight)};
}

float sceneAspect(const Eigen::AlignedBox3f& bounds) {
  const Eigen::Vector3f size = bounds.isEmpty() ? Eigen::Vector3f(Eigen::Vector3f::Ones()) : Eigen::Vector3f(bounds.sizes());
  return std::clamp(size.x() / std::max(size.y(), 1e-6f), 0.1f, 10.0f);
}

TileGrid tileGrid(int count, int width, int height, float sceneAspect, const render::TextNeeds& needs) {
  if (count <= 1) return gridOf(1, 1, width, height);
  if (count > 2) return gridOf(2, 2, width, height);
  const TileGrid sideBySide = gridOf(2, 1, width, height), stacked = gridOf(1, 2, width, height);
  return sceneScale(stacked, sceneAspect, needs) > sceneScale(sideBySide, sceneAspect, needs) ? stacked : sideBySide;
}

render::Image composeTiles(const TileGrid& grid, const std::vector<render::Image>& tiles, int width, int height) {
  render::Image frame;
  frame.width = width;
  frame.height = height;
  frame.rgba.assign(size_t(width) * size_t(height) * 4, gapShade);
  for (int index = 0; index < grid.columns * grid.rows; ++index) {
    const render::PixelRect place = grid.tile(index);
    const int left = int(place.left), top = int(place.top);
    const int w = std::min(grid.tileWidth, width - left), h = std::min(grid.tileHeight, height - top);
    for (int y = 0; y < h; ++y) {
      std::uint8_t* row = frame.rgba.data() + (size_t(top + y) * size_t(width) + size_t(left)) * 4;
      if (size_t(index) < tiles.size()) {
        std::memcpy(row, tiles[size_t(index)].rgba.data() + size_t(y) * size_t(grid.tileWidth) * 4, size_t(w) * 4);
      } else {
        std::memset(row, emptyShade, size_t(w) * 4);
      }
    }
  }
  // Opaque, as a rendered frame is.
  for (size_t i = 3; i < frame.rgba.size(); i += 4) frame.rgba[i] = 255;
  return frame;
}

SolverTiles::SolverTiles(const std::string& scene, const SimulationOptions& simulation,
                         const std::vector<std::string>& solvers, const FrameSettings& settings)
    : sceneArgument_(scene), simulation_(simulation), solvers_(solvers), settings_(settings) {
  for (const std::string& solver : solvers_) {
    SimulationOptions options = simulation_;
    options.solver = solver;
    scenes_.push_back(loadSceneWithOptions(sceneArgument_, options));
  }
  // Each tile is labelled with its solver and its error: the overlay, always.
  settings_.draw.overlay = true;
  settings_.draw.sceneName = info().name;
  std::visit([&](const auto& world) { settings_.draw.highlightConstraint = highlightedConstraint(settings_, world); },
             scenes_.front().world);
}

double SolverTiles::dt() const {
  return std::visit([](const auto& world) { return world.settings().dt; }, scenes_.front().world);
}

long SolverTiles::stepCount() const {
  return std::visit([](const auto& world) { return long(world.stepCount()); }, scenes_.front().world);
}

double SolverTiles::time() const {
  return std::visit([](const auto& world) { return world.time(); }, scenes_.front().world);
}

void SolverTiles::checkWork(long steps, const char* overrideOption) const {
  for (const Scene& scene : scenes_) {
    std::visit([&](const auto& world) { checkRunWork(world, steps, overrideOption); }, scene.world);
  }
}

void SolverTiles::frameRuns(long steps, long every) {
  RunFraming framing;
  for (const std::string& solver : solvers_) {
    SimulationOptions options = simulation_;
    options.solver = solver;
    framing.extend(frameRun(sceneArgument_, options, steps, every, settings_.draw));
  }
  tileSettings_ = settings_;
  tileSettings_.draw = framing.fixedFor(settings_.draw);
  const render::TextNeeds needs = std::visit(
      [&](const auto& world) { return render::textNeedsOf(buildDrawList(world, tileSettings_.draw)); },
      scenes_.front().world);
  grid_ = tileGrid(int(scenes_.size()), settings_.width, settings_.height, sceneAspect(framing.bounds), needs);
  tileSettings_.width = grid_.tileWidth;
  tileSettings_.height = grid_.tileHeight;
  view_ = frameView(info().camera, framing.bounds, info().dimension,
                    render::layoutFrame(grid_.tileWidth, grid_.tileHeight, needs));
  frames_ = std::make_unique<OffscreenFrames>(tileSettings_);
}

void SolverTiles::step() {
  for (Scene& scene : scenes_) std::visit([](auto& world) { stepChecked(world); }, scene.world);
}

render::Image SolverTiles::render() {
  std::vector<render::Image> tiles;
  for (const Scene& scene : scenes_) {
    const render::DrawList list =
        std::visit([&](const auto& world) { return buildDrawList(world, tileSettings_.draw); }, scene.world);
    tiles.push_back(frames_->render(list, view_));
  }
  return composeTiles(grid_, tiles, settings_.width, settings_.height);
}

}  // namespace tether::sandbox
