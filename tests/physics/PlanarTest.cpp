// A planar scene gives the same motion in 2D and in 3D: the 3D code (quaternions,
// inertia tensors, cross products of vectors) reduces to the 2D code (angles, scalars)
// when everything happens in the xy plane. Boxes with off-centre anchors make the
// rotational parts matter: a ball-and-socket pendulum of two boxes, a rod and a rope.

#include <gtest/gtest.h>

#include <memory>

#include "tests/support/TestWorlds.h"

namespace tether {
namespace {

template <int D>
typename Space<D>::Vec planar(double x, double y) {
  typename Space<D>::Vec v = Space<D>::Vec::Zero();
  v[0] = x;
  v[1] = y;
  return v;
}

template <int D>
World<D> planarScene() {
  World<D> world(testing::settingsWith<D>(planar<D>(0.0, -9.81), 1.0 / 60.0, 10, 0.2));
  const int pivot = testing::addBody<D>(world, "pivot", Shape<D>::point(), planar<D>(0, 0), 0.0);
  const int arm = testing::addBody<D>(world, "arm", Shape<D>::box(Space<D>::Vec::Constant(0.1) + planar<D>(0.4, 0.0)),
                                      planar<D>(0.5, 0.0), 2.0);
  const int bob = testing::addBody<D>(world, "bob", Shape<D>::box(Space<D>::Vec::Constant(0.2)),
                                      planar<D>(1.4, 0.3), 1.0);
  const int weight = testing::addBody<D>(world, "weight", Shape<D>::box(Space<D>::Vec::Constant(0.15)),
                                         planar<D>(1.4, -1.0), 0.5);
  if constexpr (D == 2) {
    world.bodies()[bob].angularVelocity = 3.0;
  } else {
    world.bodies()[bob].angularVelocity = Eigen::Vector3d(0, 0, 3.0);
  }
  world.addConstraint(std::make_unique<BallSocketConstraint<D>>("hinge", pivot, arm, planar<D>(0, 0),
                                                                planar<D>(-0.5, 0.0)));
  world.addConstraint(std::make_unique<DistanceConstraint<D>>("rod", arm, bob, planar<D>(0.5, 0.0),
                                                              planar<D>(-0.2, 0.1), 0.5));
  world.addConstraint(std::make_unique<RopeConstraint<D>>("rope", bob, weight, planar<D>(0.1, -0.2),
                                                          planar<D>(0.0, 0.15), 1.2));
  return world;
}

TEST(Planar, TwoAndThreeDimensionsAgree) {
  World<2> flat = planarScene<2>();
  World<3> space = planarScene<3>();
  for (int step = 1; step <= 300; ++step) {
    flat.step();
    space.step();
    for (size_t i = 0; i < flat.bodies().size(); ++i) {
      const Body<2>& b2 = flat.bodies()[i];
      const Body<3>& b3 = space.bodies()[i];
      ASSERT_NEAR(b3.position.x(), b2.position.x(), 1e-9) << b2.name << " step " << step;
      ASSERT_NEAR(b3.position.y(), b2.position.y(), 1e-9) << b2.name << " step " << step;
      ASSERT_EQ(b3.position.z(), 0.0);
      ASSERT_NEAR(b3.linearVelocity.x(), b2.linearVelocity.x(), 1e-8);
      ASSERT_NEAR(b3.linearVelocity.y(), b2.linearVelocity.y(), 1e-8);
      ASSERT_NEAR(b3.angularVelocity.z(), b2.angularVelocity, 1e-8);
      ASSERT_NEAR(b3.angularVelocity.head<2>().norm(), 0.0, 1e-12);
      // The same rotation: the body's x axis in the world.
      const Eigen::Vector3d axis3 = b3.rotation * Eigen::Vector3d::UnitX();
      const Eigen::Vector2d axis2 = Space<2>::rotate(b2.rotation, Eigen::Vector2d::UnitX());
      ASSERT_NEAR((axis3.head<2>() - axis2).norm(), 0.0, 1e-9) << b2.name << " step " << step;
    }
  }
  // The scene did move: the arm swung down and the bob turned.
  EXPECT_LT(flat.bodies()[1].position.y(), -0.2);
}

}  // namespace
}  // namespace tether
