// What a valid scene file turns into: every field lands where INTERFACE.md says.

#include <gtest/gtest.h>

#include <numbers>

#include "physics/constraints/DistanceConstraint.h"
#include "physics/constraints/RopeConstraint.h"
#include "physics/scene/SceneLoader.h"

namespace tether {
namespace {

TEST(SceneLoader, ReadsBodiesMassesAndSettings2D) {
  const Scene scene = loadScene(R"({
    "name": "test", "dimension": 2, "gravity": [0, -3], "dt": 0.01, "duration": 2,
    "solver": { "type": "gauss-seidel", "iterations": 7, "substeps": 3, "beta": 0.3,
                "slop": 0.001, "warm_start": false },
    "bodies": [
      { "name": "ground", "shape": { "type": "box", "half_extents": [5, 0.5] }, "position": [0, -1], "static": true },
      { "name": "plate", "shape": { "type": "box", "half_extents": [1, 2] }, "position": [1, 2],
        "orientation": 0.5, "linear_velocity": [1, 2], "angular_velocity": -3, "density": 2,
        "linear_damping": 0.1, "angular_damping": 0.2, "friction": 0.3, "restitution": 0.4, "collides": false },
      { "name": "ball", "shape": { "type": "circle", "radius": 0.5 }, "position": [3, 0], "inverse_mass": 4 },
      { "name": "fixed", "shape": { "type": "point" }, "position": [9, 9], "inverse_mass": 0 }
    ]
  })", "test.json");
  EXPECT_EQ(scene.info.name, "test");
  EXPECT_EQ(scene.info.dimension, 2);
  EXPECT_EQ(scene.info.duration, 2.0);
  const World<2>& world = std::get<World<2>>(scene.world);
  EXPECT_EQ(world.settings().gravity, Eigen::Vector2d(0, -3));
  EXPECT_EQ(world.settings().dt, 0.01);
  EXPECT_EQ(world.settings().solver.iterations, 7);
  EXPECT_EQ(world.settings().solver.substeps, 3);
  EXPECT_EQ(world.settings().solver.beta, 0.3);
  EXPECT_EQ(world.settings().solver.slop, 0.001);
  EXPECT_FALSE(world.settings().solver.warmStart);

  const auto bodies = world.bodies();
  ASSERT_EQ(bodies.size(), 4u);
  EXPECT_TRUE(bodies[0].isStatic());
  // Density 2 on a 2 x 4 plate: 16 kg, I = m (w^2 + h^2) / 12 = 16 * 20 / 12.
  EXPECT_DOUBLE_EQ(bodies[1].inverseMass, 1.0 / 16.0);
  EXPECT_DOUBLE_EQ(bodies[1].inverseInertiaLocal, 12.0 / (16.0 * 20.0));
  EXPECT_EQ(bodies[1].rotation, 0.5);
  EXPECT_EQ(bodies[1].linearVelocity, Eigen::Vector2d(1, 2));
  EXPECT_EQ(bodies[1].angularVelocity, -3.0);
  EXPECT_EQ(bodies[1].linearDamping, 0.1);
  EXPECT_EQ(bodies[1].angularDamping, 0.2);
  EXPECT_EQ(bodies[1].friction, 0.3);
  EXPECT_EQ(bodies[1].restitution, 0.4);
  EXPECT_FALSE(bodies[1].collides);
  // inverse_mass 4: 0.25 kg disc of radius 0.5, I = m r^2 / 2.
  EXPECT_DOUBLE_EQ(bodies[2].inverseMass, 4.0);
  EXPECT_DOUBLE_EQ(bodies[2].inverseInertiaLocal, 1.0 / (0.5 * 0.25 * 0.25));
  EXPECT_TRUE(bodies[3].isStatic());  // inverse_mass 0, as in the tutorial
}

TEST(SceneLoader, ReadsConstraintsAnchorsAndPivots3D) {
  const Scene scene = loadScene(R"({
    "dimension": 3,
    "bodies": [
      { "name": "a", "shape": { "type": "box", "half_extents": [1, 1, 1] }, "position": [0, 0, 0], "static": true },
      { "name": "b", "shape": { "type": "box", "half_extents": [1, 1, 1] }, "position": [3, 0, 0],
        "orientation": [0.7071067811865476, 0, 0, 0.7071067811865476], "mass": 2 },
      { "name": "c", "shape": { "type": "sphere", "radius": 1 }, "position": [3, 4, 0], "mass": 1 }
    ],
    "constraints": [
      { "type": "distance", "a": "a", "b": "b", "anchor_a": [1, 0, 0], "anchor_b": [0, 1, 0] },
      { "type": "rope", "name": "line", "a": "b", "b": "c", "max_length": 6 },
      { "type": "ball_socket", "name": "joint", "a": "b", "b": "c", "pivot": [3, 2, 0], "collide_connected": true }
    ]
  })", "test3.json");
  const World<3>& world = std::get<World<3>>(scene.world);
  EXPECT_EQ(world.settings().gravity, Eigen::Vector3d(0, -9.81, 0));  // the default
  EXPECT_DOUBLE_EQ(world.settings().dt, 1.0 / 60.0);
  ASSERT_EQ(world.constraints().size(), 3u);
  // Unnamed: type + position in the list. Length omitted: the distance the anchors start
  // at. b is turned 90 degrees about z, so its local (0, 1, 0) anchor is at world (2, 0, 0).
  const auto& rod = dynamic_cast<const DistanceConstraint<3>&>(*world.constraints()[0]);
  EXPECT_EQ(rod.name(), "distance1");
  EXPECT_NEAR(rod.length(), 1.0, 1e-12);
  EXPECT_NEAR(rod.positionError(world.bodies()), 0.0, 1e-12);
  const auto& rope = dynamic_cast<const RopeConstraint<3>&>(*world.constraints()[1]);
  EXPECT_EQ(rope.name(), "line");
  EXPECT_EQ(rope.maxLength(), 6.0);
  EXPECT_EQ(rope.positionError(world.bodies()), 0.0);  // slack: 4 m of 6
  // A world pivot becomes local anchors that meet there: no initial error.
  EXPECT_EQ(world.constraints()[2]->name(), "joint");
  EXPECT_NEAR(world.constraints()[2]->positionError(world.bodies()), 0.0, 1e-12);
  EXPECT_EQ(world.constraints()[2]->rowCount(), 3);
}

TEST(SceneLoader, ChainGeneratorNamesAndPlacesLinks) {
  const Scene scene = loadScene(R"({
    "dimension": 2,
    "bodies": [
      { "name": "left", "shape": { "type": "point" }, "position": [0, 0], "static": true },
      { "name": "right", "shape": { "type": "point" }, "position": [5, 0], "static": true }
    ],
    "generators": [
      { "type": "chain", "count": 4, "prefix": "bead", "from": "left", "to": "right",
        "first_position": [1, 0], "spacing": [1, 0],
        "body": { "shape": { "type": "point" }, "mass": 0.5 },
        "joint": { "type": "distance", "length": 1.25, "prefix": "link" } }
    ],
    "constraints": [ { "type": "rope", "a": "bead2", "b": "right", "max_length": 10 } ]
  })", "chain.json");
  const World<2>& world = std::get<World<2>>(scene.world);
  ASSERT_EQ(world.bodies().size(), 6u);
  for (int i = 1; i <= 4; ++i) {
    const Body<2>& bead = world.bodies()[size_t(1 + i)];
    EXPECT_EQ(bead.name, "bead" + std::to_string(i));
    EXPECT_EQ(bead.position, Eigen::Vector2d(i, 0));
    EXPECT_EQ(bead.inverseMass, 2.0);
  }
  // Explicit constraints first (they may name generated bodies), then the chain's.
  ASSERT_EQ(world.constraints().size(), 6u);
  EXPECT_EQ(world.constraints()[0]->name(), "rope1");
  const char* ends[][2] = {{"left", "bead1"}, {"bead1", "bead2"}, {"bead2", "bead3"},
                           {"bead3", "bead4"}, {"bead4", "right"}};
  for (int j = 0; j < 5; ++j) {
    const auto& joint = dynamic_cast<const DistanceConstraint<2>&>(*world.constraints()[size_t(1 + j)]);
    EXPECT_EQ(joint.name(), "link" + std::to_string(j + 1));
    EXPECT_EQ(world.bodies()[size_t(joint.bodyA())].name, ends[j][0]);
    EXPECT_EQ(world.bodies()[size_t(joint.bodyB())].name, ends[j][1]);
    EXPECT_EQ(joint.length(), 1.25);
  }
}

TEST(SceneLoader, NormalisesQuaternions) {
  const Scene scene = loadScene(R"({ "dimension": 3, "bodies": [
      { "name": "b", "shape": { "type": "box", "half_extents": [1, 1, 1] }, "position": [0, 0, 0],
        "orientation": [2, 0, 0, 0], "mass": 1 } ] })", "q.json");
  const auto& body = std::get<World<3>>(scene.world).bodies()[0];
  EXPECT_DOUBLE_EQ(body.rotation.w(), 1.0);
}

}  // namespace
}  // namespace tether
