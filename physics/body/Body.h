#pragma once
// A rigid body: pose, velocity, and inverse mass properties.
//
// Inverse mass and inverse inertia are what the solver uses (M^-1 in the tutorial):
// a static body has both zero, so no impulse moves it. A body whose inverse inertia is
// zero (a point, or a static body) has no rotational degrees of freedom to integrate.

#include <string>

#include "physics/body/Shape.h"
#include "physics/math/Space.h"

namespace tether {

template <int D>
struct Body {
  using S = Space<D>;
  using Vec = typename S::Vec;
  using Angular = typename S::Angular;
  using Rotation = typename S::Rotation;

  std::string name;
  Shape<D> shape;

  Vec position = S::zeroVec();            // centre of mass, world frame
  Rotation rotation = S::identity();      // body frame -> world frame
  Vec linearVelocity = S::zeroVec();
  Angular angularVelocity = S::zeroAngular();

  // Applied force and torque, held until changed (in addition to gravity).
  Vec force = S::zeroVec();
  Angular torque = S::zeroAngular();

  double inverseMass = 0.0;
  typename S::LocalInverseInertia inverseInertiaLocal{};  // body frame
  typename S::WorldInverseInertia inverseInertiaWorld{};  // kept in step with rotation

  double linearDamping = 0.0;   // per second: v *= 1 / (1 + h c), as in Box2D
  double angularDamping = 0.0;

  // For contacts (used once collision exists).
  double friction = 0.6;
  double restitution = 0.0;
  bool collides = true;

  // Made by a controller for its own use (the ninja rope's pivots), not by the scene:
  // not drawn, not in the state file.
  bool helper = false;

  bool isStatic() const { return inverseMass == 0.0 && S::isZero(inverseInertiaLocal); }
  bool rotates() const { return !S::isZero(inverseInertiaLocal); }

  // Sets mass and inertia from the shape (mass <= 0 or infinite makes the body static).
  void setMass(double mass) {
    if (mass > 0.0 && std::isfinite(mass)) {
      inverseMass = 1.0 / mass;
      inverseInertiaLocal = shapeInverseInertia(shape, mass);
    } else {
      makeStatic();
    }
    updateWorldInertia();
  }
  void makeStatic() {
    inverseMass = 0.0;
    inverseInertiaLocal = shapeInverseInertia(shape, 0.0);
    updateWorldInertia();
  }
  void updateWorldInertia() {
    inverseInertiaWorld = S::worldInverseInertia(rotation, inverseInertiaLocal);
  }

  // A point given in the body frame, relative to the centre of mass, in world axes.
  // In 2D the cosine and sine of the angle are kept from the last call while the angle
  // stays the same: every row on the body turns its anchor by the same angle.
  Vec arm(const Vec& localPoint) const {
    if constexpr (D == 2) {
      if (!(rotation == trigAngle_)) {
        trigCos_ = std::cos(rotation);
        trigSin_ = std::sin(rotation);
        trigAngle_ = rotation;
      }
      return Vec(trigCos_ * localPoint.x() - trigSin_ * localPoint.y(), trigSin_ * localPoint.x() + trigCos_ * localPoint.y());
    } else {
      return S::rotate(rotation, localPoint);
    }
  }
  Vec worldPoint(const Vec& localPoint) const { return position + arm(localPoint); }
  // The inverse: a world point in the body frame.
  Vec localPoint(const Vec& worldPoint) const { return S::inverseRotate(rotation, Vec(worldPoint - position)); }

 private:
  // arm()'s cosine and sine of trigAngle_ (2D); a cache, not part of the body's state.
  mutable double trigAngle_ = 0.0, trigCos_ = 1.0, trigSin_ = 0.0;
};

}  // namespace tether
