#include "sandbox/bench/PeerScene.h"

#include <array>
#include <string_view>

#include "physics/constraints/HingeConstraint.h"
#include "physics/constraints/RopeConstraint.h"
#include "physics/constraints/SpringConstraint.h"
#include "physics/solvers/RowTargets.h"
#include "sandbox/bench/BenchSimulation.h"

namespace tether::sandbox {

template <int D>
std::vector<PeerJoint<D>> peerJoints(const World<D>& world) {
  if (world.settings().contacts) throw Unsupported("contacts are not given to the peers");
  if (!world.controllers().empty()) throw Unsupported("the scene has a controller");
  using Kind = typename PeerJoint<D>::Kind;
  std::vector<PeerJoint<D>> joints;
  for (const auto& constraint : world.constraints()) {
    PeerJoint<D> joint;
    joint.name = constraint->name();
    joint.bodyA = constraint->bodyA();
    joint.bodyB = constraint->bodyB();
    joint.anchorA = constraint->anchorA();
    joint.anchorB = constraint->anchorB();
    joint.collideConnected = constraint->collideConnected();
    const std::string_view type = constraint->typeName();
    if (type == "ball_socket") {
      joint.kind = Kind::Pin;
    } else if (type == "weld") {
      joint.kind = Kind::Weld;
    } else if (type == "distance") {
      joint.kind = Kind::Rod;
      joint.length = static_cast<const AnchorDistanceConstraint<D>&>(*constraint).length();
    } else if (type == "rope") {
      joint.kind = Kind::Rope;
      joint.length = static_cast<const RopeConstraint<D>&>(*constraint).maxLength();
    } else if (type == "spring") {
      joint.kind = Kind::Spring;
      joint.length = static_cast<const SpringConstraint<D>&>(*constraint).length();
      // k and c as Tether's row has them (hertz and damping ratio on the row's effective
      // mass at the start), so that both engines run the same spring.
      std::array<Row<D>, Constraint<D>::maxRows> rows;
      constraint->buildRows(world.bodies(), rows.data());
      const SpringCoefficients spring = springOf(rows[0]);
      joint.stiffness = spring.k;
      joint.damping = spring.c;
    } else if (type == "hinge" && D == 2) {
      joint.kind = Kind::Hinge;
      const AxisDrive<D>& drive = static_cast<const HingeConstraint<D>&>(*constraint).drive();
      joint.limited = drive.limited;
      joint.lower = drive.lower;
      joint.upper = drive.upper;
      joint.motor = drive.motor;
      joint.motorSpeed = drive.speed;
      joint.maxMotorTorque = drive.maxForce;
    } else {
      throw Unsupported("no peer joint for a " + std::string(type) + " constraint ('" + constraint->name() + "')");
    }
    joints.push_back(joint);
  }
  return joints;
}

template std::vector<PeerJoint<2>> peerJoints<2>(const World<2>&);
template std::vector<PeerJoint<3>> peerJoints<3>(const World<3>&);

}  // namespace tether::sandbox
