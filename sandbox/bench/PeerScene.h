#pragma once
// What the peer engines read of a Tether scene: its bodies as they are, and its
// constraints sorted by kind, with the numbers each kind needs. One reading, so that
// Box2D and Bullet are built from the same description, and one list of what a peer
// cannot build (which it reports instead of approximating).

#include <string>
#include <vector>

#include "physics/world/World.h"

namespace tether::sandbox {

template <int D>
struct PeerJoint {
  enum class Kind { Pin, Rod, Rope, Weld, Spring, Hinge };
  using Vec = typename Space<D>::Vec;
  Kind kind = Kind::Pin;
  std::string name;
  int bodyA = 0, bodyB = 0;
  Vec anchorA = Space<D>::zeroVec(), anchorB = Space<D>::zeroVec();  // body frames, from the centre of mass
  double length = 0.0;                // rod, rope (its maximum), spring (rest)
  double stiffness = 0.0, damping = 0.0;  // spring: k (N/m), c (N s/m)
  bool collideConnected = false;
  // Hinge (2D): limits and motor, as Tether's AxisDrive.
  bool limited = false, motor = false;
  double lower = 0.0, upper = 0.0, motorSpeed = 0.0, maxMotorTorque = 0.0;
};

// The scene's joints for a peer. Throws Unsupported for what no peer is given: contacts,
// orientation and prismatic constraints, 3D hinges, controllers.
template <int D>
std::vector<PeerJoint<D>> peerJoints(const World<D>& world);

}  // namespace tether::sandbox
