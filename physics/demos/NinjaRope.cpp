#include "physics/demos/NinjaRope.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "physics/collision/RayCast.h"

namespace tether {

namespace {

using Vec = Eigen::Vector2d;

double cross(const Vec& a, const Vec& b) { return a.x() * b.y() - a.y() * b.x(); }

// Whether p lies strictly inside the triangle (a, b, c), either winding.
bool insideTriangle(const Vec& p, const Vec& a, const Vec& b, const Vec& c) {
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
  auto rope = std::make_unique<RopeConstraint<2>>("ninja_rope", pivotBody_, worm_, Vec::Zero(), Vec::Zero(), settings_.maxLength);
  rope->setAttached(false);
  rope->setCollideConnected(true);  // the pivot body does not collide; the worm still meets girders
  rope_ = static_cast<RopeConstraint<2>*>(&world.addConstraint(std::move(rope)));
  wormBefore_ = world.bodies()[size_t(worm_)].position;
}

void NinjaRope::saveState(std::vector<double>& out) const {
  out.push_back(double(pivots_.size()));
  for (const Vec& p : pivots_) out.insert(out.end(), {p.x(), p.y()});
  out.push_back(double(bendSigns_.size()));
  for (int sign : bendSigns_) out.push_back(sign);
  out.insert(out.end(), {fixedLength_, reelSpeed_, swing_, double(nextAction_), wormBefore_.x(), wormBefore_.y(),
                         double(wrapsMade_), double(unwrapsMade_)});
}

void NinjaRope::restoreState(std::span<const double> in) {
  auto count = [&](size_t at) { return at < in.size() && in[at] >= 0.0 && in[at] < 1e6 ? size_t(in[at]) : size_t(-1); };
  const size_t pivots = count(0);
  const size_t bends = pivots == size_t(-1) ? size_t(-1) : count(1 + 2 * pivots);
  if (bends == size_t(-1) || in.size() != 2 + 2 * pivots + bends + 8) {
    throw std::invalid_argument("ninja rope: the saved state does not fit its pivots and bends");
  }
  size_t k = 1;
  pivots_.clear();
  for (size_t i = 0; i < pivots; ++i, k += 2) pivots_.emplace_back(in[k], in[k + 1]);
  ++k;  // the number of bends
  bendSigns_.clear();
  for (size_t i = 0; i < bends; ++i) bendSigns_.push_back(int(in[k++]));
  fixedLength_ = in[k++];
  reelSpeed_ = in[k++];
  swing_ = in[k++];
  nextAction_ = size_t(in[k++]);
  wormBefore_ = Vec(in[k], in[k + 1]);
  k += 2;
  wrapsMade_ = int(in[k++]);
  unwrapsMade_ = int(in[k++]);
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
    }
  }
}

bool NinjaRope::fire(World<2>& world, const Vec& aim) {
  if (!(aim.norm() > 0.0)) return false;
  const Vec direction = aim.normalized();
  const Vec from = world.bodies()[size_t(worm_)].position;
  const auto hit = rayCast<2>(world.bodies(), from, direction, settings_.maxLength, worm_, true);
  if (!hit) return false;
  pivots_.assign(1, Vec(hit->point + cornerOffset * hit->normal));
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
  bendSigns_.clear();
  fixedLength_ = 0.0;
  reelSpeed_ = 0.0;
}

void NinjaRope::setFreeSegment(const Vec& pivot, double maxLength) {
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
  const Vec worm = bodies[size_t(worm_)].position;
  // Unwrap first (the worm came back round the last corner), then wrap on any corner
  // the free segment swept across since the last step; a few of each per step at most.
  // A step that unwrapped does not wrap: the worm has just swung back across that line.
  int unwrapped = 0;
  while (unwrapped < 4 && unwrapOne(worm)) ++unwrapped;
  for (int k = 0; unwrapped == 0 && k < 4 && wrapOne(bodies, wormBefore_, worm); ++k) {}
}

bool NinjaRope::unwrapOne(const Vec& worm) {
  if (pivots_.size() < 2) return false;
  const Vec& corner = pivots_.back();
  const Vec& previous = pivots_[pivots_.size() - 2];
  const double bend = cross(corner - previous, worm - corner);
  if (bend * bendSigns_.back() > 0.0) return false;  // still bent the way it wrapped
  const double segment = (corner - previous).norm();
  pivots_.pop_back();
  bendSigns_.pop_back();
  fixedLength_ -= segment;
  setFreeSegment(pivots_.back(), rope_->maxLength() + segment);
  ++unwrapsMade_;
  return true;
}

bool NinjaRope::wrapOne(std::span<const Body<2>> bodies, const Vec& before, const Vec& after) {
  const Vec pivot = pivots_.back();
  // The corner the rope meets first as it turns about the pivot from `before`: the one
  // at the smallest angle from the old rope direction.
  std::optional<Vec> best;
  double bestAngle = 0.0;
  const Vec from = before - pivot;
  for (const Body<2>& body : bodies) {
    if (!body.isStatic() || !body.collides || body.shape.type != ShapeType::Box) continue;
    for (int v = 0; v < 4; ++v) {
      const Vec local((v & 1) ? -body.shape.halfExtents.x() : body.shape.halfExtents.x(),
                      (v & 2) ? -body.shape.halfExtents.y() : body.shape.halfExtents.y());
      // Just outside the corner, along its diagonal, so the rope line clears the girder.
      const Vec corner = body.worldPoint(local + cornerOffset * local.normalized());
      if ((corner - pivot).norm() < 10.0 * cornerOffset) continue;  // the pivot's own corner
      if (!insideTriangle(corner, pivot, before, after)) continue;
      const double angle = std::abs(std::atan2(cross(from, corner - pivot), from.dot(corner - pivot)));
      if (!best || angle < bestAngle) best = corner, bestAngle = angle;
    }
  }
  if (!best) return false;
  const double segment = (*best - pivot).norm();
  if (segment >= rope_->maxLength()) return false;  // the corner is beyond the rope's reach
  bendSigns_.push_back(cross(*best - pivot, after - *best) >= 0.0 ? 1 : -1);
  pivots_.push_back(*best);
  fixedLength_ += segment;
  // The worm crossed the corner's line during the step, so the bent rope is a few
  // millimetres longer than the straight one was (the triangle inequality): the rope
  // keeps that much, rather than jerk the worm back by it.
  setFreeSegment(*best, std::max(rope_->maxLength() - segment, (after - *best).norm()));
  ++wrapsMade_;
  return true;
}

NinjaRope* findNinjaRope(const World<2>& world) {
  for (const auto& controller : world.controllers()) {
    if (auto* rope = dynamic_cast<NinjaRope*>(controller.get())) return rope;
  }
  return nullptr;
}

}  // namespace tether
