#pragma once
// Destructible ground for a 2D level, as in Worms: a bitmap of solid cells (the level
// image) whose outline, traced by marching squares and simplified, is the shape of one
// static body the other bodies collide with and ropes hook onto. An explosion carves a
// crater (the cells within its radius become air) and the outline is traced again.
//
// The terrain is a controller so that the world owns it beside the game logic that
// carves it; it does nothing at a step of its own. Its body's shape is replaced by a new
// outline after every carve (the old one is never changed, so a copy of a world is not
// disturbed).

#include <memory>
#include <optional>
#include <string>

#include "physics/collision/SegmentChain.h"
#include "physics/terrain/TerrainBitmap.h"
#include "physics/world/World.h"

namespace tether {

struct TerrainSettings {
  std::string name = "terrain";  // of its body
  // Metres: the simplified outline stays this close to the traced one (corners are kept
  // as traced, OutlineSimplify.h). Below 0, the default: one cell, which straightens the
  // staircase marching squares makes of any slope.
  double simplifyTolerance = -1.0;
  double friction = 0.6;
  double restitution = 0.0;
};

class Terrain final : public Controller<2> {
 public:
  using Vec = Eigen::Vector2d;

  // Adds the terrain's static body (at the bitmap's origin, unrotated) to the world.
  Terrain(World<2>& world, TerrainBitmap bitmap, TerrainSettings settings = {});

  void beforeStep(World<2>&) override {}
  // The craters carved so far, in order: restored, they are carved again in the level as
  // it was first loaded (the carve is exact, so the ground is the same cell for cell).
  void saveState(std::vector<double>& out) const override;
  void restoreState(World<2>& world, std::span<const double> in) override;

  // Turns every solid cell whose centre lies within radius of centre into air, then
  // traces the outline again (only when a cell changed). Returns the cells removed.
  int carve(World<2>& world, const Vec& centre, double radius);

  // Whether a solid cell's centre lies within distance of point: ground under a hook.
  bool groundNear(const Vec& point, double distance) const;

  // The last crater carved (for drawing its blast), if any: where, how big, and when.
  struct Crater {
    Vec centre = Vec::Zero();
    double radius = 0.0;
    double time = 0.0;
  };
  const std::optional<Crater>& lastCrater() const { return lastCrater_; }

  const TerrainBitmap& bitmap() const { return bitmap_; }
  int body() const { return body_; }
  const SegmentChain& outline() const { return *outline_; }
  double simplifyTolerance() const { return tolerance_; }
  int cratersMade() const { return craters_; }

 private:
  void traceOutline();

  int carveAt(World<2>& world, const Vec& centre, double radius, double time);

  TerrainBitmap bitmap_;
  TerrainBitmap original_;  // as loaded, before any crater
  std::vector<Crater> carved_;  // every crater that removed ground, in order
  double tolerance_;
  int body_ = -1;
  std::shared_ptr<const SegmentChain> outline_;
  int craters_ = 0;
  std::optional<Crater> lastCrater_;
};

// The world's terrain, or nullptr when it has none.
Terrain* findTerrain(const World<2>& world);

}  // namespace tether
