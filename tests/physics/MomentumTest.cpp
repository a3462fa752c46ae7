// Conservation laws. Without gravity, a free body keeps its momentum, and constraint
// impulses are equal and opposite (J^T lambda has no net force), so a joined system keeps
// its linear momentum to round-off; with central rods between point masses (or any
// anchors in 2D) it keeps its angular momentum too.

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "physics/world/Measures.h"
#include "tests/support/TestWorlds.h"

namespace tether {
namespace {

TEST(Momentum, FreeBodyMovesInAStraightLine) {
  World<3> world(testing::settingsWith<3>(Eigen::Vector3d::Zero(), 0.01, 10));
  const int b = testing::addBody<3>(world, "box", Shape<3>::box({0.5, 1.0, 1.5}), {1, 2, 3}, 4.0);
  world.bodies()[b].linearVelocity = {0.5, -1.0, 2.0};
  for (int i = 0; i < 100; ++i) world.step();
  EXPECT_EQ(linearMomentum(world), Eigen::Vector3d(2.0, -4.0, 8.0));
  EXPECT_TRUE(world.bodies()[b].position.isApprox(Eigen::Vector3d(1.5, 1.0, 5.0), 1e-13));
}

// |L(t) - L(0)| / |L(0)| after 5 s of a free asymmetric box, stepped at rate hz.
double tumblingMomentumDrift(double hz) {
  World<3> world(testing::settingsWith<3>(Eigen::Vector3d::Zero(), 1.0 / hz, 10));
  const int b = testing::addBody<3>(world, "box", Shape<3>::box({0.2, 0.5, 1.0}), {0, 0, 0}, 3.0);
  // Mostly about the intermediate axis: the tumble of the Dzhanibekov effect, where w
  // turns right round while L = I w must stay fixed.
  world.bodies()[b].angularVelocity = {1.0, 4.0, 0.3};
  const Eigen::Vector3d L0 = angularMomentum(world);
  const Eigen::Vector3d w0 = world.bodies()[b].angularVelocity;
  double farthest = 0.0;
  for (int i = 0; i < int(hz) * 5; ++i) {
    world.step();
    farthest = std::max(farthest, (world.bodies()[b].angularVelocity - w0).norm());
  }
  EXPECT_GT(farthest, 0.5 * w0.norm()) << "w swings far from where it started: it tumbles";
  return (angularMomentum(world) - L0).norm() / L0.norm();
}

TEST(Momentum, TumblingBoxKeepsItsAngularMomentum) {
  // The implicit gyroscopic step is first order: a few percent over five seconds of an
  // intermediate-axis tumble at 240 Hz, halving with the step.
  const double coarse = tumblingMomentumDrift(240.0);
  const double fine = tumblingMomentumDrift(960.0);
  EXPECT_LT(coarse, 0.03);
  EXPECT_LT(fine, 0.3 * coarse);
  EXPECT_LT(fine, 0.008);
}

template <int D>
void checkJoinedPairConservesMomentum(bool pointMasses) {
  using Vec = typename Space<D>::Vec;
  World<D> world(testing::settingsWith<D>(Vec::Zero(), 1.0 / 60.0, 10));
  auto shape = pointMasses ? Shape<D>::point() : Shape<D>::box(Vec::Constant(0.3));
  const int a = testing::addBody<D>(world, "a", shape, Vec::Zero(), 1.0);
  const int b = testing::addBody<D>(world, "b", shape, Vec(Vec::UnitX()), 3.0);
  world.bodies()[a].linearVelocity = Vec(2.0 * Vec::UnitY());
  world.bodies()[b].linearVelocity = Vec(-1.0 * Vec::UnitY() + 0.5 * Vec::UnitX());
  Vec anchorA = Vec::Zero(), anchorB = Vec::Zero();
  if (!pointMasses) {
    anchorA = Vec(0.2 * Vec::UnitY());
    anchorB = Vec(-0.1 * Vec::UnitX());
  }
  world.addConstraint(std::make_unique<DistanceConstraint<D>>("rod", a, b, anchorA, anchorB, 1.2));
  const Vec P0 = linearMomentum(world);
  const auto L0 = angularMomentum(world);
  for (int i = 0; i < 600; ++i) world.step();
  EXPECT_LT((linearMomentum(world) - P0).norm(), 1e-12 * (1.0 + P0.norm()));
  if constexpr (D == 2) {
    EXPECT_NEAR(angularMomentum(world), L0, 1e-11 * (1.0 + std::abs(L0)));
  } else if (pointMasses) {
    EXPECT_LT((angularMomentum(world) - L0).norm(), 1e-11 * (1.0 + L0.norm()));
  }
  EXPECT_GT(world.constraints()[0]->accumulatedImpulse()[0] * world.constraints()[0]->accumulatedImpulse()[0], 0.0)
      << "the rod did work in this test";
}

TEST(Momentum, JoinedPointMassesConserveMomentum2D) { checkJoinedPairConservesMomentum<2>(true); }
TEST(Momentum, JoinedPointMassesConserveMomentum3D) { checkJoinedPairConservesMomentum<3>(true); }
TEST(Momentum, JoinedBoxesConserveMomentum2D) { checkJoinedPairConservesMomentum<2>(false); }
TEST(Momentum, JoinedBoxesConserveLinearMomentum3D) { checkJoinedPairConservesMomentum<3>(false); }

}  // namespace
}  // namespace tether
