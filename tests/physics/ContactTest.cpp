// Contacts as constraints, against Newton and Coulomb: a ball resting on the ground
// carries exactly its weight (lambda = m g h) at no penetration; a sliding box
// decelerates at mu g; a head-on elastic collision of equal balls exchanges their
// velocities; Newton's cradle passes the first ball's speed to the last; contacts are
// made when bodies meet and removed when they part; a scene without contacts runs no
// collision detection.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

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

// Five equal balls touching in a row, no gravity, no strings, restitution 1; the end one
// struck at 2 m/s (from the left, then from the right, the other order of the
// contacts): each collision between two equal balls exchanges their velocities, so the
// ball at the far end leaves at 2 m/s and the others stop, momentum m v and energy
// m v^2 / 2 kept (to round-off), under every solver. (Solved all at once the struck ball
// would bounce back at -3/5 v and the four leave at 2/5 v.)
TEST(Contact, TouchingRowPassesTheImpulseToTheFarBall) {
  for (const std::string solver : {"gauss-seidel", "jacobi", "soft-step", "xpbd", "position-projection", "direct"}) {
    for (const double direction : {1.0, -1.0}) {
      SCOPED_TRACE(solver + (direction > 0 ? " from the left" : " from the right"));
      auto settings = contactSettings<2>(solver, 10, 1);
      settings.gravity = V2::Zero();
      World<2> world(settings);
      std::vector<int> balls;
      for (int i = 0; i < 5; ++i) balls.push_back(testing::addBody<2>(world, "ball" + std::to_string(i), Shape<2>::sphere(0.1), V2(0.2 * i, 0), 1.0));
      for (int i : balls) world.bodies()[size_t(i)].restitution = 1.0;
      const int struck = direction > 0 ? balls.front() : balls.back(), far = direction > 0 ? balls.back() : balls.front();
      world.bodies()[size_t(struck)].linearVelocity = V2(2.0 * direction, 0);
      for (int step = 0; step < 3; ++step) world.step();
      double momentum = 0.0, energy = 0.0;
      for (int i : balls) {
        const V2 v = world.bodies()[size_t(i)].linearVelocity;
        momentum += v.x();
        energy += 0.5 * v.squaredNorm();
        if (i != far) {
          EXPECT_NEAR(v.norm(), 0.0, 1e-9) << "ball " << i;
        }
      }
      EXPECT_NEAR(world.bodies()[size_t(far)].linearVelocity.x(), 2.0 * direction, 1e-9);
      EXPECT_NEAR(momentum, 2.0 * direction, 1e-12);
      EXPECT_NEAR(energy, 2.0, 1e-12);
    }
  }
}

// A ball dropped from 1 m onto the ground, restitution 0.8 (the ground's 0): Newton's law
// of restitution, under every solver. In the substep it would touch the ground in it
// leaves at e times the speed it closes at (the speed it had plus that substep's g h),
// from where the substep starts (up to v h = 18 mm above the ground), and rises to e^2 of
// the height it fell (to the integrator's O(v h)).
TEST(Contact, DroppedBallBouncesAtETimesItsSpeed) {
  for (const std::string solver : {"gauss-seidel", "jacobi", "soft-step", "xpbd", "position-projection", "direct"}) {
    SCOPED_TRACE(solver);
    World<3> world(contactSettings<3>(solver, 10, 4));
    addPlane(world);
    const int ball = testing::addBody<3>(world, "ball", Shape<3>::sphere(0.1), V3(0, 1.1, 0), 1.0);
    world.bodies()[size_t(ball)].restitution = 0.8;
    const double h = world.settings().dt / 4.0;
    double lowest = 1.1, highest = 0.0, closing = 0.0, leaving = 0.0;
    for (int substep = 0; substep < 120 * 4; ++substep) {  // it lands at 0.45 s, is up again at 1.17 s
      const double before = world.bodies()[size_t(ball)].linearVelocity.y();
      world.advanceSubstep();
      const Body<3>& b = world.bodies()[size_t(ball)];
      if (leaving == 0.0 && b.linearVelocity.y() > 0.0) {
        closing = -before + 9.81 * h;
        leaving = b.linearVelocity.y();
      }
      if (leaving == 0.0) lowest = b.position.y();
      else highest = std::max(highest, b.position.y());
    }
    ASSERT_GT(leaving, 0.0);
    std::printf("dropped ball, %-20s closes at %.4f m/s, leaves at %.4f m/s; fell %.4f m, rose %.4f m\n", solver.c_str(),
                closing, leaving, 1.1 - lowest, highest - lowest);
    EXPECT_NEAR(closing, std::sqrt(2.0 * 9.81 * 1.0), 0.05);  // 4.43 m/s
    EXPECT_NEAR(leaving, 0.8 * closing, 1e-9);
    EXPECT_GT(lowest, 0.1);  // the collision came before it touched the ground
    EXPECT_NEAR(highest - lowest, 0.8 * 0.8 * (1.1 - lowest), 0.02);
  }
}

// Newton's cradle: the first ball, let go from 30 degrees, hits the row; the last ball
// leaves with at least 90 % of the speed the first had when it struck (equal balls,
// e = 1: each collision between two exchanges their velocities). Measured for every
// solver at the scene's 8 substeps, and at fewer substeps: a ball moving more than the
// 5 mm gap in a substep (1.58 m/s x 2 ms = 3.3 mm at 8 substeps; at 4, 6.6 mm) closes
// two contacts in one substep; solved together they spread the momentum over the row
// (last/first 0.72 at 4 substeps, 0.68 at 2, before the collision pass), resolved one
// at a time by the collision pass (CollisionPass.h) they stay collisions between two.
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

TEST(Contact, NewtonsCradleNeedsNoSubstepShorterThanTheGap) {
  for (int substeps : {1, 2, 4, 8, 16}) {
    const double ratio = cradleSpeedRatio("gauss-seidel", substeps);
    std::printf("cradle, gauss-seidel, %2d substeps: last/first %.3f\n", substeps, ratio);
    EXPECT_GE(ratio, 0.95) << substeps << " substeps";
  }
}

// Newton's cradle as one is built: five equal balls exactly touching, restitution 1, on
// V strings (1 m long, anchors 0.3 m either side: the balls hang L = sqrt(1 - 0.3^2) m
// below the bar), the first let go from 30 degrees, dt 1/240, one substep. A contact
// solve of all four contacts at once parts the first pair and keeps the others shut: the
// first ball bounces back at -3/5 v, the other four leave at 2/5 v (the last rises to
// 16 % of the release height). In the cradle the impulse passes from ball to ball, each
// collision between two equal balls exchanging their velocities (momentum and energy
// kept): the last ball leaves at the first's speed and rises to the release height
// L (1 - cos 30 deg), the middle balls stay where they hang; then the last swings back,
// and the impulse passes the other way, up to the first.
struct TouchingCradle {
  double lastRise = 0.0;    // the last ball's highest point above where it hangs, first swing
  double firstRise = 0.0;   // the first ball's, after the last has swung back
  double middleSwing = 0.0; // the farthest the middle balls move from where they hang
  double speedRatio = 0.0;  // the last ball's speed as it leaves over the first's as it strikes
};

TouchingCradle runTouchingCradle(const std::string& solver) {
  Scene scene = testing::loadBuiltinScene("newtons_cradle_touching");
  auto& world = std::get<World<3>>(scene.world);
  if (!solver.empty()) {
    auto settings = world.settings();
    settings.solver.type = solver;
    world.setSettings(settings);
  }
  const double hangs = world.bodies()[size_t(world.findBody("ball2"))].position.y();
  std::vector<V3> rest;
  for (const char* name : {"ball1", "ball2", "ball3", "ball4", "ball5"}) {
    rest.push_back(world.bodies()[size_t(world.findBody(name))].position);
  }
  const int first = world.findBody("ball1"), last = world.findBody("ball5");
  TouchingCradle result;
  double strike = 0.0;
  const int steps = int(std::lround(2.3 / world.settings().dt));  // a period is 1.96 s
  for (int step = 0; step < steps; ++step) {
    const double before = world.bodies()[size_t(first)].linearVelocity.norm();
    world.step();
    const double t = world.time();
    const Body<3>& a = world.bodies()[size_t(first)];
    const Body<3>& z = world.bodies()[size_t(last)];
    if (strike == 0.0 && a.linearVelocity.norm() < 0.5 * before) strike = before;
    if (t < 1.3) {  // the last ball's swing out: it is back at about 1.47 s
      result.lastRise = std::max(result.lastRise, z.position.y() - hangs);
      result.speedRatio = std::max(result.speedRatio, z.linearVelocity.norm());
    } else {
      result.firstRise = std::max(result.firstRise, a.position.y() - hangs);
    }
    for (int i = 1; i <= 3; ++i) {
      const V3& p = world.bodies()[size_t(world.findBody("ball" + std::to_string(i + 1)))].position;
      result.middleSwing = std::max(result.middleSwing, (p - rest[size_t(i)]).norm());
    }
  }
  EXPECT_GT(strike, 1.5);  // sqrt(2 g L (1 - cos 30 deg)) = 1.58 m/s
  result.speedRatio /= strike;
  return result;
}

TEST(Contact, TouchingCradlePassesTheImpulseFromBallToBall) {
  const double L = std::sqrt(1.0 - 0.3 * 0.3);
  const double release = L * (1.0 - std::cos(30.0 * 3.14159265358979323846 / 180.0));  // 0.128 m
  // "": the scene as shipped (Gauss-Seidel, 10 iterations); before the collision pass,
  // under every solver: the last ball 16 %, the middle ones 20 cm.
  for (const std::string solver : {"", "gauss-seidel", "jacobi", "soft-step", "xpbd", "position-projection", "direct"}) {
    SCOPED_TRACE(solver);
    const TouchingCradle run = runTouchingCradle(solver);
    std::printf("touching cradle, %-20s last rises %.1f %%, first %.1f %% of the release height, middle balls %.1f mm, "
                "last/first speed %.3f\n",
                solver.c_str(), 100.0 * run.lastRise / release, 100.0 * run.firstRise / release, 1000.0 * run.middleSwing,
                run.speedRatio);
    EXPECT_GT(run.lastRise, 0.81 * release);
    EXPECT_LT(run.lastRise, 1.01 * release);  // no energy from nowhere
    EXPECT_GT(run.firstRise, 0.81 * release);
    EXPECT_LT(run.middleSwing, 0.02);
    EXPECT_GT(run.speedRatio, 0.98);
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
