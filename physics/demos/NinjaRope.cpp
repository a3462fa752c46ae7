#include "physics/demos/NinjaRope.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "physics/collision/ConvexCorners.h"
#include "physics/collision/RayCast.h"
#include "physics/terrain/Terrain.h"

namespace tether {

namespace {

using Vec2 = Eigen::Vector2d;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Whether p lies strictly inside the triangle (a, b, c), either winding.
bool insideTriangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  const double d1 = cross(b - a, p - a), d2 = cross(c - b, p - b), d3 = cross(a - c, p - c);
  return (d1 > 0 && d2 > 0 && d3 > 0) || (d1 < 0 && d2 < 0 && d3 < 0);
}

}  // namespace

NinjaRope::NinjaRope(World<2>& world, NinjaRopeSettings settings) : settings_(std::move(settings)) {
  worm_ = world.findBody(settings_.worm);
  if (worm_ < 0) throw std::invalid_argument("no body named '" + settings_.worm + "'");
  if (world.bodies()[size_t(worm_)].isStatic()) throw std::invalid_argument("the worm '" + settings_.worm + "' is static");
  Body<2> pivot;
  pivot.name = settings_.worm + " rope pivot";
  pivot.collides = false;
  pivot.helper = true;
  pivot.makeStatic();
  pivotBody_ = world.addBody(std::move(pivot));
  auto rope = std::make_unique<RopeConstraint<2>>("ninja_rope", pivotBody_, worm_, Vec2::Zero(), Vec2::Zero(), settings_.maxLength);
  rope->setAttached(false);
  rope->setCollideConnected(true);  // the pivot body does not collide; the worm still meets girders
  rope_ = static_cast<RopeConstraint<2>*>(&world.addConstraint(std::move(rope)));
  wormBefore_ = world.bodies()[size_t(worm_)].position;
  setAim(settings_.aim);
}

void NinjaRope::saveState(std::vector<double>& out) const {
  out.push_back(double(pivots_.size()));
  for (const Vec2& p : pivots_) out.insert(out.end(), {p.x(), p.y()});
  out.push_back(double(bendSigns_.size()));
  for (int sign : bendSigns_) out.push_back(sign);
  out.push_back(double(pivotBodies_.size()));
  for (int body : pivotBodies_) out.push_back(body);
  out.insert(out.end(), {fixedLength_, reelSpeed_, swing_, double(nextAction_), wormBefore_.x(), wormBefore_.y(),
                         double(wrapsMade_), double(unwrapsMade_), aim_.x(), aim_.y(), double(releasesByExplosion_)});
}

void NinjaRope::restoreState(World<2>& world, std::span<const double> in) {
  auto count = [&](size_t at) { return at < in.size() && in[at] >= 0.0 && in[at] < 1e6 ? size_t(in[at]) : size_t(-1); };
  const size_t pivots = count(0);
  const size_t bends = pivots == size_t(-1) ? size_t(-1) : count(1 + 2 * pivots);
  const size_t hooked = bends == size_t(-1) ? size_t(-1) : count(2 + 2 * pivots + bends);
  if (hooked == size_t(-1) || in.size() != 3 + 2 * pivots + bends + hooked + 11) {
    throw std::invalid_argument("ninja rope: the saved state does not fit its pivots and bends");
  }
  size_t k = 1;
  pivots_.clear();
  for (size_t i = 0; i < pivots; ++i, k += 2) pivots_.emplace_back(in[k], in[k + 1]);
  ++k;  // the number of bends
  bendSigns_.clear();
  for (size_t i = 0; i < bends; ++i) bendSigns_.push_back(int(in[k++]));
  ++k;  // the number of pivot bodies
  pivotBodies_.clear();
  for (size_t i = 0; i < hooked; ++i) {
    const int body = int(in[k++]);
    if (body < 0 || size_t(body) >= world.bodies().size()) throw std::invalid_argument("ninja rope: a pivot on no body");
    pivotBodies_.push_back(body);
  }
  fixedLength_ = in[k++];
  reelSpeed_ = in[k++];
  swing_ = in[k++];
  nextAction_ = size_t(in[k++]);
  wormBefore_ = Vec2(in[k], in[k + 1]);
  k += 2;
  wrapsMade_ = int(in[k++]);
  unwrapsMade_ = int(in[k++]);
  aim_ = Vec2(in[k], in[k + 1]);
  k += 2;
  releasesByExplosion_ = int(in[k++]);
}

void NinjaRope::beforeStep(World<2>& world) {
  runTimeline(world);
  Body<2>& worm = world.bodies()[size_t(worm_)];
  if (attached()) wrapAndUnwrap(world.bodies());
  worm.force.x() = swing_ * settings_.swingForce;
  wormBefore_ = worm.position;
}

void NinjaRope::runTimeline(World<2>& world) {
  // Actions due by this step's start (a small tolerance: times are sums of dt).
  const double now = world.time() + 1e-9;
  while (nextAction_ < settings_.actions.size() && settings_.actions[nextAction_].time <= now) {
    const NinjaRopeAction& action = settings_.actions[nextAction_++];
    switch (action.kind) {
      case NinjaRopeAction::Kind::Fire: fire(world, action.direction); break;
      case NinjaRopeAction::Kind::Release: release(); break;
      case NinjaRopeAction::Kind::Reel: setReelSpeed(action.value); break;
      case NinjaRopeAction::Kind::Swing: setSwing(action.value); break;
      case NinjaRopeAction::Kind::Explode: explode(world, action.direction, action.value); break;
    }
  }
}

void NinjaRope::setAim(const Vec2& aim) {
  if (aim.norm() > 0.0 && aim.allFinite()) aim_ = aim.normalized();
}

std::optional<Vec2> NinjaRope::aimedPoint(const World<2>& world) const {
  const auto hit = rayCast<2>(world.bodies(), world.bodies()[size_t(worm_)].position, aim_, settings_.maxLength, worm_, true);
  if (!hit) return std::nullopt;
  return hit->point;
}

bool NinjaRope::fire(World<2>& world, const Vec2& aim) {
  if (!(aim.norm() > 0.0)) return false;
  setAim(aim);
  const Vec2 from = world.bodies()[size_t(worm_)].position;
  const auto hit = rayCast<2>(world.bodies(), from, aim_, settings_.maxLength, worm_, true);
  if (!hit) return false;
  pivots_.assign(1, Vec2(hit->point + cornerOffset * hit->normal));
  pivotBodies_.assign(1, hit->body);
  bendSigns_.clear();
  fixedLength_ = 0.0;
  rope_->setAttached(true);
  setFreeSegment(pivots_.back(), std::max((from - pivots_.back()).norm(), settings_.minLength));
  wormBefore_ = from;
  return true;
}

void NinjaRope::release() {
  rope_->setAttached(false);
  pivots_.clear();
  pivotBodies_.clear();
  bendSigns_.clear();
  fixedLength_ = 0.0;
  reelSpeed_ = 0.0;
}

void NinjaRope::setFreeSegment(const Vec2& pivot, double maxLength) {
  rope_->setAnchorA(pivot);  // the pivot body sits at the origin, unrotated: local = world
  rope_->setMaxLength(maxLength);
}

void NinjaRope::beforeSubstep(World<2>&, double h) { reel(h); }

// Reeling changes the free segment only, a substep at a time, within [minLength,
// maxLength] for the whole rope and never below a centimetre for the free segment. The
// rope's row is told the rate, so its target moves through the substep (Row::rate).
void NinjaRope::reel(double h) {
  rope_->setLengthRate(0.0);
  if (reelSpeed_ == 0.0 || !attached()) return;
  const double before = rope_->maxLength();
  const double whole = std::clamp(length() + reelSpeed_ * h, settings_.minLength, settings_.maxLength);
  rope_->setMaxLength(std::max(whole - fixedLength_, 0.01));
  rope_->setLengthRate((rope_->maxLength() - before) / h);
}

void NinjaRope::wrapAndUnwrap(std::span<const Body<2>> bodies) {
  const Vec2 worm = bodies[size_t(worm_)].position;
  // Unwrap first (the worm came back round the last corner), then wrap on any corner
  // the free segment swept across since the last step; a few of each per step at most.
  // A step that unwrapped does not wrap: the worm has just swung back across that line.
  int unwrapped = 0;
  while (unwrapped < 4 && unwrapOne(worm)) ++unwrapped;
  for (int k = 0; unwrapped == 0 && k < 4 && wrapOne(bodies, wormBefore_, worm); ++k) {}
}

bool NinjaRope::unwrapOne(const Vec2& worm) {
  if (pivots_.size() < 2) return false;
  const Vec2& corner = pivots_.back();
  const Vec2& previous = pivots_[pivots_.size() - 2];
  const double bend = cross(corner - previous, worm - corner);
  if (bend * bendSigns_.back() > 0.0) return false;  // still bent the way it wrapped
  const double segment = (corner - previous).norm();
  pivots_.pop_back();
  pivotBodies_.pop_back();
  bendSigns_.pop_back();
  fixedLength_ -= segment;
  setFreeSegment(pivots_.back(), rope_->maxLength() + segment);
  ++unwrapsMade_;
  return true;
}

bool NinjaRope::wrapOne(std::span<const Body<2>> bodies, const Vec2& before, const Vec2& after) {
  const Vec2 pivot = pivots_.back();
  // The corner the rope meets first as it turns about the pivot from `before`: the one
  // at the smallest angle from the old rope direction.
  std::optional<Vec2> best;
  int bestBody = -1;
  double bestAngle = 0.0;
  const Vec2 from = before - pivot;
  for (size_t b = 0; b < bodies.size(); ++b) {
    const Body<2>& body = bodies[b];
    if (!body.isStatic() || !body.collides) continue;
    // Just outside each corner, so the rope line clears the ground on both sides of it.
    forEachConvexCorner(body, cornerOffset, [&](const Vec2& corner) {
      if ((corner - pivot).norm() < 10.0 * cornerOffset) return;  // the pivot's own corner
      if (!insideTriangle(corner, pivot, before, after)) return;
      const double angle = std::abs(std::atan2(cross(from, corner - pivot), from.dot(corner - pivot)));
      if (!best || angle < bestAngle) best = corner, bestAngle = angle, bestBody = int(b);
    });
  }
  if (!best) return false;
  const double segment = (*best - pivot).norm();
  if (segment >= rope_->maxLength()) return false;  // the corner is beyond the rope's reach
  bendSigns_.push_back(cross(*best - pivot, after - *best) >= 0.0 ? 1 : -1);
  pivots_.push_back(*best);
  pivotBodies_.push_back(bestBody);
  fixedLength_ += segment;
  // The worm crossed the corner's line during the step, so the bent rope is a few
  // millimetres longer than the straight one was (the triangle inequality): the rope
  // keeps that much, rather than jerk the worm back by it.
  setFreeSegment(*best, std::max(rope_->maxLength() - segment, (after - *best).norm()));
  ++wrapsMade_;
  return true;
}

int NinjaRope::explode(World<2>& world, const Vec2& centre, double radius) {
  Terrain* terrain = findTerrain(world);
  if (!terrain) return 0;
  const int removed = terrain->carve(world, centre, radius);
  if (removed > 0) letGoOfLostGround(world);
  return removed;
}

// The side the rope bends to at wrap pivot k: the sign of the turn from the segment
// into the pivot to the segment out of it (towards the next pivot, or the worm).
int NinjaRope::bendSign(size_t k, const Vec2& worm) const {
  const Vec2& next = k + 1 < pivots_.size() ? pivots_[k + 1] : worm;
  return cross(pivots_[k] - pivots_[k - 1], next - pivots_[k]) >= 0.0 ? 1 : -1;
}

// After a crater: the hook lets go when no ground is left within reach of it on the
// terrain it hooked; a corner of the terrain the rope wrapped round that has no ground
// left is dropped from the pivots, and the rope keeps its whole length.
void NinjaRope::letGoOfLostGround(const World<2>& world) {
  const Terrain* terrain = findTerrain(world);
  if (!terrain || !attached()) return;
  const double reach = groundReachInCells * terrain->bitmap().cellSize;
  auto lost = [&](size_t k) { return pivotBodies_[k] == terrain->body() && !terrain->groundNear(pivots_[k], reach); };
  if (lost(0)) {
    release();
    ++releasesByExplosion_;
    return;
  }
  const double whole = length();
  bool dropped = false;
  for (size_t k = pivots_.size(); k-- > 1;) {
    if (!lost(k)) continue;
    pivots_.erase(pivots_.begin() + long(k));
    pivotBodies_.erase(pivotBodies_.begin() + long(k));
    dropped = true;
  }
  if (!dropped) return;
  const Vec2 worm = world.bodies()[size_t(worm_)].position;
  fixedLength_ = 0.0;
  bendSigns_.clear();
  for (size_t k = 1; k < pivots_.size(); ++k) {
    fixedLength_ += (pivots_[k] - pivots_[k - 1]).norm();
    bendSigns_.push_back(bendSign(k, worm));
  }
  setFreeSegment(pivots_.back(), std::max(whole - fixedLength_, (worm - pivots_.back()).norm()));
}

NinjaRope* findNinjaRope(const World<2>& world) {
  for (const auto& controller : world.controllers()) {
    if (auto* rope = dynamic_cast<NinjaRope*>(controller.get())) return rope;
  }
  return nullptr;
}

}  // namespace tether
