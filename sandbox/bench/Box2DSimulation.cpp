#include "sandbox/bench/Box2DSimulation.h"

#include <box2d/box2d.h>

#include <vector>

#include "sandbox/bench/PeerScene.h"

namespace tether::sandbox {

namespace {

b2Vec2 toB2(const Eigen::Vector2d& v) { return b2Vec2(float(v.x()), float(v.y())); }

class Box2DSimulation final : public BenchSimulation<2> {
 public:
  Box2DSimulation(const Effort& effort, const World<2>& scene)
      : world_(toB2(scene.settings().gravity)), effort_(effort), h_(float(scene.settings().dt / effort.substeps)) {
    world_.SetAllowSleeping(false);
    const std::vector<PeerJoint<2>> joints = peerJoints(scene);
    for (const Body<2>& body : scene.bodies()) {
      b2BodyDef def;
      def.type = body.isStatic() ? b2_staticBody : b2_dynamicBody;
      def.position = toB2(body.position);
      def.angle = float(body.rotation);
      def.linearVelocity = toB2(body.linearVelocity);
      def.angularVelocity = float(body.angularVelocity);
      def.linearDamping = float(body.linearDamping);
      def.angularDamping = float(body.angularDamping);
      def.fixedRotation = !body.rotates();
      b2Body* made = world_.CreateBody(&def);
      if (!body.isStatic()) {
        b2MassData mass;
        mass.mass = float(1.0 / body.inverseMass);
        mass.center = b2Vec2(0.0f, 0.0f);
        mass.I = body.rotates() ? float(1.0 / body.inverseInertiaLocal) : 0.0f;
        made->SetMassData(&mass);
      }
      bodies_.push_back(made);
    }
    using Kind = PeerJoint<2>::Kind;
    for (const PeerJoint<2>& joint : joints) {
      b2Body* a = bodies_[size_t(joint.bodyA)];
      b2Body* b = bodies_[size_t(joint.bodyB)];
      const float referenceAngle = b->GetAngle() - a->GetAngle();
      switch (joint.kind) {
        case Kind::Pin:
        case Kind::Hinge: {
          b2RevoluteJointDef def;
          def.bodyA = a;
          def.bodyB = b;
          def.localAnchorA = toB2(joint.anchorA);
          def.localAnchorB = toB2(joint.anchorB);
          def.referenceAngle = referenceAngle;
          def.enableLimit = joint.limited;
          def.lowerAngle = float(joint.lower);
          def.upperAngle = float(joint.upper);
          def.enableMotor = joint.motor;
          def.motorSpeed = float(joint.motorSpeed);
          def.maxMotorTorque = float(joint.maxMotorTorque);
          def.collideConnected = joint.collideConnected;
          world_.CreateJoint(&def);
          break;
        }
        case Kind::Rod:
        case Kind::Rope:
        case Kind::Spring: {
          b2DistanceJointDef def;
          def.bodyA = a;
          def.bodyB = b;
          def.localAnchorA = toB2(joint.anchorA);
          def.localAnchorB = toB2(joint.anchorB);
          def.length = float(joint.length);
          def.minLength = joint.kind == Kind::Rod ? float(joint.length) : 0.0f;
          def.maxLength = joint.kind == Kind::Spring ? FLT_MAX : float(joint.length);
          def.stiffness = float(joint.stiffness);
          def.damping = float(joint.damping);
          def.collideConnected = joint.collideConnected;
          world_.CreateJoint(&def);
          break;
        }
        case Kind::Weld: {
          b2WeldJointDef def;
          def.bodyA = a;
          def.bodyB = b;
          def.localAnchorA = toB2(joint.anchorA);
          def.localAnchorB = toB2(joint.anchorB);
          def.referenceAngle = referenceAngle;
          def.collideConnected = joint.collideConnected;
          world_.CreateJoint(&def);
          break;
        }
      }
    }
  }

  void step() override {
    for (int s = 0; s < effort_.substeps; ++s) {
      world_.Step(h_, effort_.iterations, effort_.positionIterations);
      const b2Profile& profile = world_.GetProfile();  // milliseconds
      seconds_.solver += 1e-3 * (double(profile.solveInit) + double(profile.solveVelocity) + double(profile.solvePosition));
      seconds_.velocity += 1e-3 * double(profile.solveVelocity);
    }
  }

  SolverSeconds solverSeconds() const override { return seconds_; }

  void copyState(World<2>& mirror) const override {
    const auto to = mirror.bodies();
    for (size_t i = 0; i < bodies_.size(); ++i) {
      const b2Body* body = bodies_[i];
      to[i].position = Eigen::Vector2d(body->GetPosition().x, body->GetPosition().y);
      to[i].rotation = body->GetAngle();
      to[i].linearVelocity = Eigen::Vector2d(body->GetLinearVelocity().x, body->GetLinearVelocity().y);
      to[i].angularVelocity = body->GetAngularVelocity();
    }
  }

 private:
  b2World world_;
  Effort effort_;
  float h_;
  std::vector<b2Body*> bodies_;
  SolverSeconds seconds_{0.0, 0.0};
};

}  // namespace

std::unique_ptr<BenchSimulation<2>> makeBox2DSimulation(const Effort& effort, const World<2>& scene) {
  return std::make_unique<Box2DSimulation>(effort, scene);
}

}  // namespace tether::sandbox
