#pragma once
// The Worms ninja rope (2D): a worm (any dynamic body) fires a rope along an aim; a ray
// cast finds the girder it hooks onto; the worm swings on it, reels in and out, and lets
// go. The rope is a rope constraint (a maximum length, so it goes slack when the worm
// moves inward) from the last pivot to the worm; the pivots are a static body of their
// own, so the rope can hook anything static.
//
// Wrapping, as in the game: when the rope's free segment sweeps across a corner in a
// step (the corner lies in the triangle of last pivot, worm before, worm after), the
// corner becomes the new pivot and the free segment loses the length now fixed between
// the two pivots. When the worm swings back until the rope straightens at that corner
// (the bend there changes sign), the pivot is removed and the length returned. Corners
// are those of static boxes (girders) and the convex corners of a terrain's outline
// (collision/ConvexCorners.h).
//
// On a terrain (terrain/Terrain.h), an explosion carves a crater; a rope whose hook has
// no ground left under it lets go, and a corner it was wrapped round that is gone is no
// longer a pivot (the rope runs straight past where it was).
//
// Input comes from the keyboard (sandbox view) or from a timeline of actions in the
// scene file, applied at the start of the first step at or after their time; both call
// the same functions, so a timeline replays what a player did.

#include <optional>
#include <string>
#include <vector>

#include "physics/constraints/RopeConstraint.h"
#include "physics/world/World.h"

namespace tether {

struct NinjaRopeAction {
  enum class Kind { Fire, Release, Reel, Swing, Explode };
  double time = 0.0;
  Kind kind = Kind::Fire;
  Eigen::Vector2d direction = Eigen::Vector2d::UnitY();  // Fire: the aim; Explode: the centre
  // Reel: m/s (negative reels in, 0 stops); Swing: -1 left .. 1 right; Explode: radius, m
  double value = 0.0;
};

struct NinjaRopeSettings {
  std::string worm;          // the body that fires and swings
  double maxLength = 15.0;   // metres: the longest rope (and the ray cast's reach)
  double minLength = 0.5;    // metres: reeling in stops here
  double swingForce = 0.0;   // newtons, along x, while swinging (also walks on the ground)
  Eigen::Vector2d aim = Eigen::Vector2d(0.5, 0.8660254037844386);  // where the worm aims first (60 degrees)
  double explosionRadius = 1.0;  // metres: a crater made from the keyboard (sandbox view)
  std::vector<NinjaRopeAction> actions;  // in time order
};

class NinjaRope final : public Controller<2> {
 public:
  using Vec = Eigen::Vector2d;
  static constexpr double cornerOffset = 1e-3;  // a wrap pivot sits this far outside its corner
  // A hook on a terrain holds while a solid cell's centre lies within this many cells of
  // it (a flat face's cells are half a cell behind it; the simplified outline strays up
  // to a cell more).
  static constexpr double groundReachInCells = 2.0;

  // Adds the pivot body ("<worm> rope pivot") and the rope (named "ninja_rope", not
  // attached) to the world. Throws std::invalid_argument when the worm is not a
  // dynamic body of the world.
  NinjaRope(World<2>& world, NinjaRopeSettings settings);

  void beforeStep(World<2>& world) override;
  void beforeSubstep(World<2>& world, double h) override;
  // Pivots and their bends, the fixed length, reel and swing, the timeline's place, the
  // worm's last position, the wrap counts (the rope constraint keeps its own).
  void saveState(std::vector<double>& out) const override;
  void restoreState(World<2>& world, std::span<const double> in) override;

  // --- input -------------------------------------------------------------------------
  // Aims there and casts along the aim from the worm; hooks the first static body within
  // maxLength. Returns false (and stays as it was, but for the aim) when nothing is hit.
  bool fire(World<2>& world, const Vec& aim);
  void release();
  void setAim(const Vec& aim);
  // Where the aim's ray first meets static ground within maxLength, if it does.
  std::optional<Vec> aimedPoint(const World<2>& world) const;
  // Carves a crater in the world's terrain (nothing without one) and lets go of ground
  // that is gone. Returns the cells removed.
  int explode(World<2>& world, const Vec& centre, double radius);
  void setReelSpeed(double metresPerSecond) { reelSpeed_ = metresPerSecond; }
  void setSwing(double direction) { swing_ = std::clamp(direction, -1.0, 1.0); }

  // --- state ---------------------------------------------------------------------------
  bool attached() const { return rope_->attached(); }
  const Vec& aim() const { return aim_; }  // unit
  // The hook point, then the corners the rope is wrapped around, world.
  const std::vector<Vec>& pivots() const { return pivots_; }
  // The whole rope: the fixed segments between pivots plus the free segment's maximum.
  double length() const { return fixedLength_ + rope_->maxLength(); }
  // The free segment's maximum length (the rope constraint's).
  double freeLength() const { return rope_->maxLength(); }
  int worm() const { return worm_; }
  const RopeConstraint<2>& rope() const { return *rope_; }
  const NinjaRopeSettings& settings() const { return settings_; }
  int wrapsMade() const { return wrapsMade_; }
  int unwrapsMade() const { return unwrapsMade_; }
  int releasesByExplosion() const { return releasesByExplosion_; }

 private:
  void runTimeline(World<2>& world);
  void reel(double h);
  void wrapAndUnwrap(std::span<const Body<2>> bodies);
  bool unwrapOne(const Vec& worm);
  bool wrapOne(std::span<const Body<2>> bodies, const Vec& before, const Vec& after);
  int bendSign(size_t pivot, const Vec& worm) const;
  void setFreeSegment(const Vec& pivot, double maxLength);
  void letGoOfLostGround(const World<2>& world);

  NinjaRopeSettings settings_;
  int worm_ = -1;
  int pivotBody_ = -1;
  RopeConstraint<2>* rope_ = nullptr;
  std::vector<Vec> pivots_;
  std::vector<int> bendSigns_;  // per wrap pivot (pivots_[k], k >= 1): the side the rope bends to
  std::vector<int> pivotBodies_;  // per pivot: the body it hooks or wraps round
  double fixedLength_ = 0.0;
  double reelSpeed_ = 0.0;
  double swing_ = 0.0;
  size_t nextAction_ = 0;
  Vec wormBefore_ = Vec::Zero();
  Vec aim_ = Vec::UnitY();
  int wrapsMade_ = 0;
  int unwrapsMade_ = 0;
  int releasesByExplosion_ = 0;
};

// The world's ninja rope, or nullptr when it has none.
NinjaRope* findNinjaRope(const World<2>& world);

}  // namespace tether
