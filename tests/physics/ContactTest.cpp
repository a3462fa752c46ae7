// Contacts as constraints, against Newton and Coulomb: a ball resting on the ground
// carries exactly its weight (lambda = m g h) at no penetration; a sliding box
// decelerates at mu g; a head-on elastic collision of equal balls exchanges their
// velocities; Newton's cradle passes the first ball's speed to the last; contacts are
// made when bodies meet and removed when they part; a scene without contacts runs no
// collision detection.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "physics/world/Measures.h"
#include "tests/support/SceneFiles.h"
#include "tests/support/TestWorlds.h"

namespace tether {
namespace {

using V2 = Eigen::Vector2d;
using V3 = Eigen::Vector3d;

template <int D>
WorldSettings<D> contactSettings(const std::string& solver, int iterations = 8, int substeps = 4) {
  auto s = testing::settingsWith<D>(typename Space<D>::Vec(-9.81 * Space<D>::Vec::Unit(1)), 1.0 / 60.0, iterations, 0.2,
                                    true, substeps);
  s.solver.type = solver;
  s.contacts = true;
  return s;
}

template <int D>
int addPlane(World<D>& world) {
  Body<D> ground;
  ground.name = "ground";
  ground.shape = Shape<D>::plane(Space<D>::Vec::Unit(1));
  ground.makeStatic();
  return world.addBody(std::move(ground));
}

// A 2 kg ball dropped onto the ground comes to rest on it: at rest its contact carries
// its weight, m g per second of impulse, and it sinks no further than the slop.
TEST(Contact, BallRestsOnTheGroundCarryingItsWeight) {
  for (const std::string solver : {"gauss-seidel", "soft-step", "xpbd", "direct", "position-projection", "avbd"}) {
    SCOPED_TRACE(solver);
    World<3> world(contactSettings<3>(solver));
    addPlane(world);
    const int ball = testing::addBody<3>(world, "ball", Shape<3>::sphere(0.25), V3(0, 1.0, 0), 2.0);
    for (int step = 0; step < 180; ++step) world.step();
    const Body<3>& b = world.bodies()[size_t(ball)];
    ASSERT_EQ(world.contacts().size(), 1u);
    EXPECT_NEAR(b.position.y(), 0.25, 0.006);  // slop 5 mm under Baumgarte
    EXPECT_LT(b.linearVelocity.norm(), 1e-6);
    const double impulse = world.contacts()[0]->lastStepImpulse()[0];
    EXPECT_NEAR(impulse, 2.0 * 9.81 * world.settings().dt, 1e-6);
  }
}

// Before it lands there is no contact; it is made as the ball arrives (speculatively,
// within a step of touching) and removed when the ball is lifted away.
TEST(Contact, IsMadeWhenBodiesMeetAndRemovedWhenTheyPart) {
  World<2> world(contactSettings<2>("gauss-seidel"));
  addPlane(world);
  const int ball = testing::addBody<2>(world, "ball", Shape<2>::sphere(0.5), V2(0, 3.0), 1.0);
  world.step();
  EXPECT_TRUE(world.contacts().empty());
  for (int step = 0; step < 120; ++step) world.step();
  EXPECT_EQ(world.contacts().size(), 1u);
  world.bodies()[size_t(ball)].linearVelocity = V2(0, 5.0);
  for (int step = 0; step < 10; ++step) world.step();
  EXPECT_TRUE(world.contacts().empty());
}

// A box sliding on the ground at 4 m/s with friction 0.5 (both bodies' 0.5) decelerates
// at mu g and stops after v^2 / (2 mu g); Coulomb's law, whatever the solver.
TEST(Contact, SlidingBoxDeceleratesAtMuG) {
  for (const std::string solver : {"gauss-seidel", "soft-step", "direct", "avbd"}) {
    SCOPED_TRACE(solver);
    World<3> world(contactSettings<3>(solver));
    const int ground = addPlane(world);
    world.bodies()[size_t(ground)].friction = 0.5;
    const int box = testing::addBody<3>(world, "box", Shape<3>::box(V3(0.5, 0.25, 0.5)), V3(0, 0.25, 0), 10.0);
    world.bodies()[size_t(box)].friction = 0.5;
    for (int step = 0; step < 5; ++step) world.step();  // settle onto the ground
    world.bodies()[size_t(box)].linearVelocity = V3(4.0, 0, 0);
    const double x0 = world.bodies()[size_t(box)].position.x();
    world.step();
    const double v1 = world.bodies()[size_t(box)].linearVelocity.x();
    EXPECT_NEAR(v1, 4.0 - 0.5 * 9.81 * world.settings().dt, 1e-3);
    for (int step = 0; step < 120; ++step) world.step();
    const Body<3>& b = world.bodies()[size_t(box)];
    EXPECT_LT(std::abs(b.linearVelocity.x()), 1e-6);
    EXPECT_NEAR(b.position.x() - x0, 16.0 / (2.0 * 0.5 * 9.81), 0.05);
    EXPECT_LT(std::abs(b.angularVelocity.norm()), 1e-3);  // it slides flat, no tipping
  }
}

// Equal balls, head on, restitution 1, no gravity: velocities are exchanged (momentum
// and energy conserved), as for a perfectly elastic collision.
TEST(Contact, ElasticHeadOnCollisionExchangesVelocities) {
  auto settings = contactSettings<2>("gauss-seidel");
  settings.gravity = V2::Zero();
  World<2> world(settings);
  const int a = testing::addBody<2>(world, "a", Shape<2>::sphere(0.5), V2(0, 0), 1.0);
  const int b = testing::addBody<2>(world, "b", Shape<2>::sphere(0.5), V2(3, 0), 1.0);
  for (int i : {a, b}) world.bodies()[size_t(i)].restitution = 1.0;
  world.bodies()[size_t(a)].linearVelocity = V2(3.0, 0);
  for (int step = 0; step < 60; ++step) world.step();
  EXPECT_NEAR(world.bodies()[size_t(a)].linearVelocity.x(), 0.0, 1e-9);
  EXPECT_NEAR(world.bodies()[size_t(b)].linearVelocity.x(), 3.0, 1e-9);
}

// Newton's cradle: the first ball, let go from 30 degrees, hits the row; the last ball
// leaves with at least 90 % of the speed the first had when it struck. Measured for
// every solver at the scene's 8 substeps, and at fewer substeps, where it fails: each
// collision must be between two balls, so a ball must move less than the 5 mm gap in
// a substep (1.58 m/s x 2 ms = 3.3 mm at 8 substeps; at 4, 6.6 mm, and two contacts
// share one substep: sequential impulses then spread the momentum over the row).
double cradleSpeedRatio(const std::string& solver, int substeps) {
  Scene scene = testing::loadBuiltinScene("newtons_cradle");
  auto& world = std::get<World<3>>(scene.world);
  auto settings = world.settings();
  if (!solver.empty()) settings.solver.type = solver;
  if (substeps > 0) settings.solver.substeps = substeps;
  world.setSettings(settings);
  const int first = world.findBody("ball1"), last = world.findBody("ball5");
  double firstStrike = 0.0, lastLeaves = 0.0;
  for (int step = 0; step < 60; ++step) {  // the first half-swing and the collision
    const double before = world.bodies()[size_t(first)].linearVelocity.norm();
    world.step();
    if (firstStrike == 0.0 && world.bodies()[size_t(first)].linearVelocity.norm() < 0.5 * before) firstStrike = before;
    lastLeaves = std::max(lastLeaves, world.bodies()[size_t(last)].linearVelocity.norm());
  }
  EXPECT_GT(firstStrike, 1.5);  // sqrt(2 g L (1 - cos 30 deg)) = 1.59 m/s for the 0.95 m strings
  return lastLeaves / firstStrike;
}

TEST(Contact, NewtonsCradlePassesMomentumDownTheRow) {
  EXPECT_GE(cradleSpeedRatio("", 0), 0.9);  // the scene as shipped: default solver, 8 substeps
  for (const std::string solver : {"gauss-seidel", "jacobi", "soft-step", "xpbd", "position-projection", "direct"}) {
    const double ratio = cradleSpeedRatio(solver, 0);
    std::printf("cradle, %-20s 8 substeps: last/first %.3f\n", solver.c_str(), ratio);
    EXPECT_GE(ratio, 0.9) << solver;
  }
}

TEST(Contact, NewtonsCradleNeedsASubstepShorterThanTheGap) {
  for (int substeps : {2, 4, 8, 16}) {
    const double ratio = cradleSpeedRatio("gauss-seidel", substeps);
    std::printf("cradle, gauss-seidel, %2d substeps: last/first %.3f\n", substeps, ratio);
    if (substeps <= 4) EXPECT_LT(ratio, 0.8);
    else EXPECT_GE(ratio, 0.95);
  }
}

// A world without "contacts" makes none, even with bodies overlapping.
TEST(Contact, OffMeansNoCollisionDetection) {
  auto settings = contactSettings<2>("gauss-seidel");
  settings.contacts = false;
  World<2> world(settings);
  addPlane(world);
  testing::addBody<2>(world, "ball", Shape<2>::sphere(0.5), V2(0, 0), 1.0);
  world.step();
  EXPECT_TRUE(world.contacts().empty());
  EXPECT_TRUE(world.rows().empty());
}

// Box on the ground: four contact points in 3D (two in 2D), at rest level.
TEST(Contact, BoxRestsFlatOnItsCorners) {
  World<3> world(contactSettings<3>("soft-step"));
  addPlane(world);
  const int box = testing::addBody<3>(world, "box", Shape<3>::box(V3(0.5, 0.3, 0.4)), V3(0, 1.0, 0), 5.0);
  world.bodies()[size_t(box)].rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, V3(1, 0, 1).normalized()));
  world.bodies()[size_t(box)].updateWorldInertia();
  for (int step = 0; step < 240; ++step) world.step();
  const Body<3>& b = world.bodies()[size_t(box)];
  EXPECT_EQ(world.contacts().size(), 4u);
  EXPECT_NEAR(b.position.y(), 0.3, 0.01);
  EXPECT_LT(b.linearVelocity.norm() + b.angularVelocity.norm(), 1e-3);
  // Level: its local y axis points up.
  EXPECT_GT((b.rotation * V3::UnitY()).y(), 0.9999);
}

// 2D boxes stacked on a static box: box against box contacts (face clipping) hold the
// stack at rest, each box its own height above the last, carrying the weight above it.
// Under the solvers that keep the position correction out of the stored impulse (soft
// step's relax pass, position projection, the exact solve); Gauss-Seidel with Baumgarte
// and warm starting, and XPBD's velocity form, leave the 5-box stack rocking at
// centimetres per second (the README's contact table).
TEST(Contact, BoxesStackIn2D) {
  for (const std::string solver : {"soft-step", "position-projection", "direct"}) {
    SCOPED_TRACE(solver);
    World<2> world(contactSettings<2>(solver, 10, 4));
    testing::addBody<2>(world, "ground", Shape<2>::box(V2(5, 0.5)), V2(0, -0.5), 0.0);
    std::vector<int> boxes;
    for (int i = 0; i < 5; ++i) {
      boxes.push_back(testing::addBody<2>(world, "box" + std::to_string(i), Shape<2>::box(V2(0.5, 0.25)),
                                          V2(0.02 * i, 0.25 + 0.52 * i), 2.0));
    }
    for (int step = 0; step < 240; ++step) world.step();
    for (int i = 0; i < 5; ++i) {
      const Body<2>& b = world.bodies()[size_t(boxes[size_t(i)])];
      EXPECT_NEAR(b.position.y(), 0.25 + 0.5 * i, 0.005 * (i + 1)) << "box " << i;
      EXPECT_LT(b.linearVelocity.norm() + std::abs(b.angularVelocity), 1e-3) << "box " << i;
      EXPECT_NEAR(b.rotation, 0.0, 1e-3);
    }
  }
}

// A box dropped corner first onto another lands flat on its face.
TEST(Contact, TiltedBoxLandsFlatIn2D) {
  World<2> world(contactSettings<2>("soft-step"));
  testing::addBody<2>(world, "ground", Shape<2>::box(V2(5, 0.5)), V2(0, -0.5), 0.0);
  const int box = testing::addBody<2>(world, "box", Shape<2>::box(V2(0.4, 0.2)), V2(0, 1.5), 1.0);
  world.bodies()[size_t(box)].rotation = 0.6;
  for (int step = 0; step < 300; ++step) world.step();
  const Body<2>& b = world.bodies()[size_t(box)];
  const double quarterTurns = b.rotation / (0.5 * 3.14159265358979323846);
  EXPECT_NEAR(quarterTurns, std::round(quarterTurns), 2e-3);  // on a face
  const double height = std::abs(std::cos(b.rotation)) * 0.2 + std::abs(std::sin(b.rotation)) * 0.4;
  EXPECT_NEAR(b.position.y(), height, 0.006);
  EXPECT_EQ(world.contacts().size(), 2u);
}

}  // namespace
}  // namespace tether
