#include "sandbox/bench/BulletSimulation.h"

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/ConstraintSolver/btFixedConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/MLCPSolvers/btDantzigSolver.h>
#include <BulletDynamics/MLCPSolvers/btMLCPSolver.h>

#include <chrono>
#include <cmath>
#include <deque>
#include <vector>

#include "sandbox/bench/PeerScene.h"

namespace tether::sandbox {

namespace {

// --- Tether's 2D and 3D types in Bullet's 3D ----------------------------------------

btVector3 toBt(const Eigen::Vector2d& v) { return btVector3(v.x(), v.y(), 0.0); }
btVector3 toBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
btQuaternion toBt(double angle) { return btQuaternion(btVector3(0, 0, 1), angle); }
btQuaternion toBt(const Eigen::Quaterniond& q) { return btQuaternion(q.x(), q.y(), q.z(), q.w()); }
btVector3 angularToBt(double w) { return btVector3(0, 0, w); }
btVector3 angularToBt(const Eigen::Vector3d& w) { return toBt(w); }

template <int D>
void setPose(Body<D>& body, const btVector3& position, const btQuaternion& rotation) {
  if constexpr (D == 2) {
    body.position = Eigen::Vector2d(position.x(), position.y());
    body.rotation = 2.0 * std::atan2(rotation.z(), rotation.w());  // a turn about z
  } else {
    body.position = Eigen::Vector3d(position.x(), position.y(), position.z());
    body.rotation = Eigen::Quaterniond(rotation.w(), rotation.x(), rotation.y(), rotation.z());
  }
}

template <int D>
void setVelocity(Body<D>& body, const btVector3& linear, const btVector3& angular) {
  if constexpr (D == 2) {
    body.linearVelocity = Eigen::Vector2d(linear.x(), linear.y());
    body.angularVelocity = angular.z();
  } else {
    body.linearVelocity = Eigen::Vector3d(linear.x(), linear.y(), linear.z());
    body.angularVelocity = Eigen::Vector3d(angular.x(), angular.y(), angular.z());
  }
}

// Mass and principal inertia; a body that does not turn in Tether (a point) gets a
// tiny inertia, which Featherstone's algorithm needs for a link pinned at its centre.
template <int D>
btVector3 inertiaOf(const Body<D>& body) {
  const double mass = 1.0 / body.inverseMass;
  const btVector3 tiny(1e-6 * mass, 1e-6 * mass, 1e-6 * mass);
  if (!body.rotates()) return tiny;
  if constexpr (D == 2) {
    const double I = 1.0 / body.inverseInertiaLocal;
    return btVector3(I, I, I);
  } else {
    btVector3 I;
    for (int k = 0; k < 3; ++k) I[k] = body.inverseInertiaLocal[k] > 0.0 ? 1.0 / body.inverseInertiaLocal[k] : tiny[k];
    return I;
  }
}

// A world that times its constraint solve.
template <class Base>
class TimedWorld final : public Base {
 public:
  using Base::Base;
  double solveSeconds = 0.0;

 protected:
  void solveConstraints(btContactSolverInfo& info) override {
    const auto start = std::chrono::steady_clock::now();
    Base::solveConstraints(info);
    solveSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
};

// The parts every Bullet world needs, in the order they must be made (and the reverse
// of the order they may go).
struct BulletBase {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
};

// --- sequential impulse and MLCP: rigid bodies and typed constraints ----------------

template <int D>
class BulletRigidSimulation final : public BenchSimulation<D> {
 public:
  BulletRigidSimulation(const Contender& contender, const Effort& effort, const World<D>& scene)
      : substeps_(effort.substeps), h_(scene.settings().dt / effort.substeps) {
    const auto joints = peerJoints(scene);
    if (contender.id == "bullet-mlcp") {
      dantzig_ = std::make_unique<btDantzigSolver>();
      solver_ = std::make_unique<btMLCPSolver>(dantzig_.get());
    } else {
      solver_ = std::make_unique<btSequentialImpulseConstraintSolver>();
    }
    world_ = std::make_unique<TimedWorld<btDiscreteDynamicsWorld>>(&base_.dispatcher, &base_.broadphase, solver_.get(),
                                                                   &base_.configuration);
    world_->setGravity(toBt(scene.settings().gravity));
    btContactSolverInfo& info = world_->getSolverInfo();
    info.m_numIterations = effort.iterations;
    if (contender.id == "bullet-mlcp") info.m_minimumSolverBatchSize = 1;  // as Bullet's MLCP demo sets it
    for (const Body<D>& body : scene.bodies()) {
      const double mass = body.isStatic() ? 0.0 : 1.0 / body.inverseMass;
      btRigidBody::btRigidBodyConstructionInfo construction(mass, nullptr, &shape_,
                                                            body.isStatic() ? btVector3(0, 0, 0) : inertiaOf(body));
      btTransform pose;
      pose.setOrigin(toBt(body.position));
      pose.setRotation(toBt(body.rotation));
      construction.m_startWorldTransform = pose;
      // Bullet damps by v *= (1 - d)^h; Tether (and Box2D) by 1 / (1 + h c) per substep.
      auto damping = [&](double c) { return c > 0.0 ? 1.0 - std::pow(1.0 + h_ * c, -1.0 / h_) : 0.0; };
      construction.m_linearDamping = damping(body.linearDamping);
      construction.m_angularDamping = damping(body.angularDamping);
      auto& made = bodies_.emplace_back(std::make_unique<btRigidBody>(construction));
      made->setActivationState(DISABLE_DEACTIVATION);
      made->setLinearVelocity(toBt(body.linearVelocity));
      made->setAngularVelocity(angularToBt(body.angularVelocity));
      if constexpr (D == 2) {
        made->setLinearFactor(btVector3(1, 1, 0));
        made->setAngularFactor(btVector3(0, 0, body.rotates() ? 1 : 0));
      } else if (!body.rotates()) {
        made->setAngularFactor(btVector3(0, 0, 0));
      }
      world_->addRigidBody(made.get(), 0, 0);  // no collision group: nothing collides
    }
    using Kind = typename PeerJoint<D>::Kind;
    for (const PeerJoint<D>& joint : joints) {
      btRigidBody& a = *bodies_[size_t(joint.bodyA)];
      btRigidBody& b = *bodies_[size_t(joint.bodyB)];
      if (joint.kind == Kind::Pin) {
        constraints_.push_back(std::make_unique<btPoint2PointConstraint>(a, b, toBt(joint.anchorA), toBt(joint.anchorB)));
      } else if (joint.kind == Kind::Weld) {
        // Both frames at the weld's point with the world's axes, as the bodies stand now.
        const btVector3 pivot = a.getWorldTransform() * toBt(joint.anchorA);
        const btTransform world(btQuaternion::getIdentity(), pivot);
        constraints_.push_back(std::make_unique<btFixedConstraint>(a, b, a.getWorldTransform().inverse() * world,
                                                                   b.getWorldTransform().inverse() * world));
      } else {
        throw Unsupported("Bullet has no distance joint (rods, ropes, springs: '" + joint.name + "')");
      }
      world_->addConstraint(constraints_.back().get(), !joint.collideConnected);
    }
  }

  ~BulletRigidSimulation() override {
    for (auto& constraint : constraints_) world_->removeConstraint(constraint.get());
    for (auto& body : bodies_) world_->removeRigidBody(body.get());
  }

  void step() override {
    for (int s = 0; s < substeps_; ++s) world_->stepSimulation(h_, 0, h_);
  }

  SolverSeconds solverSeconds() const override { return {world_->solveSeconds, world_->solveSeconds}; }

  void copyState(World<D>& mirror) const override {
    const auto to = mirror.bodies();
    for (size_t i = 0; i < bodies_.size(); ++i) {
      const btTransform& pose = bodies_[i]->getWorldTransform();
      setPose(to[i], pose.getOrigin(), pose.getRotation());
      setVelocity(to[i], bodies_[i]->getLinearVelocity(), bodies_[i]->getAngularVelocity());
    }
  }

 private:
  int substeps_;
  double h_;
  BulletBase base_;
  btEmptyShape shape_;
  std::unique_ptr<btDantzigSolver> dantzig_;
  std::unique_ptr<btConstraintSolver> solver_;
  std::unique_ptr<TimedWorld<btDiscreteDynamicsWorld>> world_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  std::vector<std::unique_ptr<btTypedConstraint>> constraints_;
};

// --- multibody: trees of links on fixed bases ----------------------------------------

template <int D>
class BulletMultiBodySimulation final : public BenchSimulation<D> {
 public:
  BulletMultiBodySimulation(const Effort& effort, const World<D>& scene)
      : substeps_(effort.substeps), h_(scene.settings().dt / effort.substeps) {
    const auto joints = peerJoints(scene);
    const auto bodies = scene.bodies();
    for (const Body<D>& body : bodies) {
      if (!body.isStatic() && (body.linearDamping > 0.0 || body.angularDamping > 0.0)) {
        throw Unsupported("multibody: damped bodies");
      }
      const bool turning = angularToBt(body.angularVelocity).length2() > 0.0;
      if (!body.isStatic() && (body.linearVelocity.squaredNorm() > 0.0 || turning)) {
        throw Unsupported("multibody: bodies that start moving");
      }
    }
    // The constraint graph as trees hanging from static bodies: parent[b] is the body
    // (and joint) b hangs from, found breadth first, so parents come before children.
    std::vector<std::vector<int>> jointsOf(bodies.size());
    for (size_t j = 0; j < joints.size(); ++j) {
      jointsOf[size_t(joints[j].bodyA)].push_back(int(j));
      jointsOf[size_t(joints[j].bodyB)].push_back(int(j));
    }
    std::vector<int> parentJoint(bodies.size(), -1), tree(bodies.size(), -1);
    for (size_t root = 0; root < bodies.size(); ++root) {
      if (!bodies[root].isStatic() || jointsOf[root].empty()) continue;
      Tree made;
      made.root = int(root);
      std::deque<int> queue{int(root)};
      tree[root] = int(trees_.size());
      while (!queue.empty()) {
        const int u = queue.front();
        queue.pop_front();
        for (int j : jointsOf[size_t(u)]) {
          if (j == parentJoint[size_t(u)]) continue;
          const int v = joints[size_t(j)].bodyA == u ? joints[size_t(j)].bodyB : joints[size_t(j)].bodyA;
          if (bodies[size_t(v)].isStatic() && bodies[size_t(u)].isStatic()) continue;  // holds nothing
          // A second way to a body already in a tree, or a second static anchor: a loop.
          if (bodies[size_t(v)].isStatic() || tree[size_t(v)] != -1) {
            throw Unsupported("multibody: the constraint graph has a loop (btMultiBody needs a tree)");
          }
          tree[size_t(v)] = tree[root];
          parentJoint[size_t(v)] = j;
          made.links.push_back(v);
          queue.push_back(v);
        }
      }
      if (!made.links.empty()) trees_.push_back(std::move(made));
    }
    for (size_t b = 0; b < bodies.size(); ++b) {
      if (!bodies[b].isStatic() && tree[b] == -1) throw Unsupported("multibody: a body hangs from no static body");
    }

    solver_ = std::make_unique<btMultiBodyConstraintSolver>();
    world_ = std::make_unique<TimedWorld<btMultiBodyDynamicsWorld>>(&base_.dispatcher, &base_.broadphase, solver_.get(),
                                                                    &base_.configuration);
    world_->setGravity(toBt(scene.settings().gravity));
    linkOf_.assign(bodies.size(), {-1, -1});
    for (size_t t = 0; t < trees_.size(); ++t) {
      Tree& made = trees_[t];
      std::vector<int> index(bodies.size(), -1);
      for (size_t k = 0; k < made.links.size(); ++k) index[size_t(made.links[k])] = int(k);
      auto multiBody = std::make_unique<btMultiBody>(int(made.links.size()), 0.0, btVector3(0, 0, 0), true, false);
      const Body<D>& root = bodies[size_t(made.root)];
      multiBody->setBasePos(toBt(root.position));
      multiBody->setWorldToBaseRot(toBt(root.rotation).inverse());
      for (size_t k = 0; k < made.links.size(); ++k) {
        const int child = made.links[k];
        const PeerJoint<D>& joint = joints[size_t(parentJoint[size_t(child)])];
        const bool childIsB = joint.bodyB == child;
        const int parent = childIsB ? joint.bodyA : joint.bodyB;
        const btVector3 parentAnchor = toBt(childIsB ? joint.anchorA : joint.anchorB);
        const btVector3 childAnchor = toBt(childIsB ? joint.anchorB : joint.anchorA);
        const Body<D>& body = bodies[size_t(child)];
        // Points in the parent's frame to the child's: R_child^T R_parent.
        const btQuaternion parentToChild = toBt(body.rotation).inverse() * toBt(bodies[size_t(parent)].rotation);
        const double mass = 1.0 / body.inverseMass;
        const int parentLink = index[size_t(parent)];  // -1: the base
        using Kind = typename PeerJoint<D>::Kind;
        if (joint.kind == Kind::Weld) {
          multiBody->setupFixed(int(k), mass, inertiaOf(body), parentLink, parentToChild, parentAnchor, -childAnchor);
        } else if (joint.kind == Kind::Pin && D == 2) {
          multiBody->setupRevolute(int(k), mass, inertiaOf(body), parentLink, parentToChild, btVector3(0, 0, 1),
                                   parentAnchor, -childAnchor, true);
        } else if (joint.kind == Kind::Pin) {
          multiBody->setupSpherical(int(k), mass, inertiaOf(body), parentLink, parentToChild, parentAnchor,
                                    -childAnchor, true);
        } else {
          throw Unsupported("multibody: no link joint for '" + joint.name + "'");
        }
        linkOf_[size_t(child)] = {int(t), int(k)};
      }
      multiBody->finalizeMultiDof();
      multiBody->setLinearDamping(0.0);
      multiBody->setAngularDamping(0.0);
      multiBody->setMaxCoordinateVelocity(1e30);
      multiBody->setHasSelfCollision(false);
      world_->addMultiBody(multiBody.get());
      made.body = std::move(multiBody);
    }
  }

  ~BulletMultiBodySimulation() override {
    for (Tree& tree : trees_) world_->removeMultiBody(tree.body.get());
  }

  void step() override {
    for (int s = 0; s < substeps_; ++s) world_->stepSimulation(h_, 0, h_);
  }

  SolverSeconds solverSeconds() const override { return {world_->solveSeconds, world_->solveSeconds}; }

  void copyState(World<D>& mirror) const override {
    const auto to = mirror.bodies();
    btAlignedObjectArray<btQuaternion> scratchRotations;
    btAlignedObjectArray<btVector3> scratchOrigins;
    std::vector<btVector3> omega, velocity;
    for (const Tree& tree : trees_) {
      btMultiBody& body = *tree.body;
      body.forwardKinematics(scratchRotations, scratchOrigins);
      omega.resize(size_t(body.getNumLinks()) + 1);
      velocity.resize(size_t(body.getNumLinks()) + 1);
      body.compTreeLinkVelocities(omega.data(), velocity.data());  // [0]: the base, then link k at k + 1
      for (size_t k = 0; k < tree.links.size(); ++k) {
        Body<D>& into = to[size_t(tree.links[k])];
        // (btMultiBody::localDirToWorld walks the tree to the base: the cached pose does not.)
        const btTransform& pose = body.getLink(int(k)).m_cachedWorldTransform;
        setPose(into, pose.getOrigin(), pose.getRotation());
        setVelocity(into, pose.getBasis() * velocity[k + 1], pose.getBasis() * omega[k + 1]);
      }
    }
  }

 private:
  struct Tree {
    int root = -1;           // the static body that is the fixed base
    std::vector<int> links;  // the bodies hanging from it, parents first
    std::unique_ptr<btMultiBody> body;
  };

  int substeps_;
  double h_;
  BulletBase base_;
  std::unique_ptr<btMultiBodyConstraintSolver> solver_;
  std::unique_ptr<TimedWorld<btMultiBodyDynamicsWorld>> world_;
  std::vector<Tree> trees_;
  std::vector<std::pair<int, int>> linkOf_;  // body -> (tree, link)
};

}  // namespace

template <int D>
std::unique_ptr<BenchSimulation<D>> makeBulletSimulation(const Contender& contender, const Effort& effort,
                                                         const World<D>& scene) {
  if (contender.id == "bullet-multibody") return std::make_unique<BulletMultiBodySimulation<D>>(effort, scene);
  return std::make_unique<BulletRigidSimulation<D>>(contender, effort, scene);
}

template std::unique_ptr<BenchSimulation<2>> makeBulletSimulation<2>(const Contender&, const Effort&, const World<2>&);
template std::unique_ptr<BenchSimulation<3>> makeBulletSimulation<3>(const Contender&, const Effort&, const World<3>&);

}  // namespace tether::sandbox
