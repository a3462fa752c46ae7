// Hinge, weld, prismatic, motor and spring: each against what the joint means, not
// against the code's own output. Most run the demo scenes as shipped (so the demos are
// tested), and check analytic answers: a motor at its torque limit accelerates at
// tau / I, a spring of f hertz oscillates with period 1/f, a critically damped one does
// not overshoot.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "physics/constraints/BallSocketConstraint.h"
#include "physics/constraints/HingeConstraint.h"
#include "physics/constraints/OrientationConstraint.h"
#include "physics/constraints/PrismaticConstraint.h"
#include "physics/constraints/WeldConstraint.h"
#include "tests/support/SceneFiles.h"
#include "tests/support/TestWorlds.h"

namespace tether {
namespace {

using testing::loadBuiltinScene;

template <class T, int D>
const T& constraintNamed(const World<D>& world, const std::string& name) {
  for (const auto& c : world.constraints()) {
    if (c->name() == name) return dynamic_cast<const T&>(*c);
  }
  throw std::runtime_error("no constraint " + name);
}

// The door turns about its hinge axis only: the angle between the frame's and the
// door's axis stays below 1e-4 rad while gravity pulls the door's free edge down, and
// the door stops at its upper limit (100 degrees) without passing it.
TEST(Hinge, DoorStaysOnItsAxisAndWithinItsLimits) {
  Scene scene = loadBuiltinScene("door");
  auto& world = std::get<World<3>>(scene.world);
  const auto& hinge = constraintNamed<HingeConstraint<3>>(world, "hinge");
  const double upper = hinge.drive().upper;
  double worstAxis = 0.0, highest = -1.0, worstPivot = 0.0;
  for (int step = 0; step < 240; ++step) {
    world.step();
    worstAxis = std::max(worstAxis, hinge.axisError(world.bodies()));
    highest = std::max(highest, hinge.angle(world.bodies()));
    const auto& door = world.bodies()[size_t(hinge.bodyB())];
    const auto& frame = world.bodies()[size_t(hinge.bodyA())];
    worstPivot = std::max(worstPivot, (door.worldPoint(hinge.anchorB()) - frame.worldPoint(hinge.anchorA())).norm());
  }
  EXPECT_LT(worstAxis, 1e-4);
  EXPECT_LT(worstPivot, 1e-3);
  EXPECT_GT(highest, upper - 0.05);     // it reached the limit (pushed at 2 rad/s from 0)...
  EXPECT_LT(highest, upper + 2e-3);     // ...and did not pass it
  EXPECT_NEAR(hinge.angle(world.bodies()), upper, 0.05);  // it rests there (no restitution)
}

// A 2D door swinging back against its lower limit from either side: never below it.
TEST(Hinge, LowerLimitHoldsIn2D) {
  World<2> world(testing::settingsWith<2>(Eigen::Vector2d::Zero(), 1.0 / 60.0, 8, 0.2));
  const int post = testing::addBody<2>(world, "post", Shape<2>::point(), Eigen::Vector2d::Zero(), 0.0);
  const int door = testing::addBody<2>(world, "door", Shape<2>::box(Eigen::Vector2d(0.5, 0.05)), Eigen::Vector2d(0.5, 0), 10.0);
  world.bodies()[size_t(door)].angularVelocity = -3.0;  // turning towards the lower limit
  AxisDrive<2> drive;
  drive.limited = true;
  drive.lower = -0.3;
  drive.upper = 1.0;
  auto& hinge = dynamic_cast<HingeConstraint<2>&>(world.addConstraint(std::make_unique<HingeConstraint<2>>(
      "hinge", world.bodies(), post, door, Eigen::Vector2d::Zero(), Eigen::Vector2d(-0.5, 0), Eigen::Vector2d::UnitX(), drive)));
  double lowest = 0.0;
  for (int step = 0; step < 120; ++step) {
    world.step();
    lowest = std::min(lowest, hinge.angle(world.bodies()));
  }
  EXPECT_GT(lowest, -0.3 - 2e-3);
  EXPECT_LT(lowest, -0.3 + 0.05);
}

// The windmill's motor: from rest, the sails spin up no faster than the torque limit
// allows, omega' <= tau_max / I about the pivot, and then run at the target speed.
TEST(Motor, ReachesItsSpeedWithinItsTorqueLimit) {
  Scene scene = loadBuiltinScene("windmill");
  auto& world = std::get<World<2>>(scene.world);
  const auto& motor = constraintNamed<HingeConstraint<2>>(world, "motor");
  const double target = motor.drive().speed, maxTorque = motor.drive().maxForce;
  const double h = world.substepLength();
  double worstTorque = 0.0;
  double reachedAt = -1.0;
  for (int step = 0; step < 480; ++step) {
    world.step();
    // The motor row is the last of the hinge's rows; its impulse over a step is torque * dt.
    const double torque = std::abs(motor.lastStepImpulse()[size_t(motor.rowCount() - 1)]) / world.settings().dt;
    worstTorque = std::max(worstTorque, torque);
    if (reachedAt < 0.0 && std::abs(motor.angularSpeed(world.bodies()) - target) < 1e-3 * target) reachedAt = world.time();
  }
  EXPECT_LE(worstTorque, maxTorque * (1.0 + 1e-9));
  ASSERT_GT(reachedAt, 0.0) << "never reached its speed";
  // The fastest spin-up the limit allows, ignoring gravity: t = omega I / tau.
  const Body<2>& sails = world.bodies()[size_t(motor.bodyB())];
  const Body<2>& weight = world.bodies()[2];
  const double armLength = (weight.position - sails.position).norm();
  const double inertia = 1.0 / sails.inverseInertiaLocal + (1.0 / weight.inverseMass) * armLength * armLength +
                         1.0 / weight.inverseInertiaLocal;
  EXPECT_GT(reachedAt, target * inertia / maxTorque * 0.9);
  // And the speed holds: after 8 s it still turns at the target, against the weight.
  EXPECT_NEAR(motor.angularSpeed(world.bodies()), target, 1e-3 * target);
  (void)h;
}

// A free wheel (no gravity) on a motor whose torque is too small to reach the speed
// within the test: omega(t) = tau t / I exactly (the motor saturates every substep).
TEST(Motor, SaturatedMotorAcceleratesAtTorqueOverInertia) {
  World<2> world(testing::settingsWith<2>(Eigen::Vector2d::Zero(), 1.0 / 60.0, 4));
  const int axle = testing::addBody<2>(world, "axle", Shape<2>::point(), Eigen::Vector2d::Zero(), 0.0);
  const int wheel = testing::addBody<2>(world, "wheel", Shape<2>::sphere(0.5), Eigen::Vector2d::Zero(), 4.0);
  AxisDrive<2> drive;
  drive.motor = true;
  drive.speed = 100.0;
  drive.maxForce = 2.0;  // N m
  world.addConstraint(std::make_unique<HingeConstraint<2>>("motor", world.bodies(), axle, wheel, Eigen::Vector2d::Zero(),
                                                           Eigen::Vector2d::Zero(), Eigen::Vector2d::UnitX(), drive));
  for (int step = 0; step < 60; ++step) world.step();
  const double inertia = 0.5 * 4.0 * 0.25;
  EXPECT_NEAR(world.bodies()[size_t(wheel)].angularVelocity, 2.0 * 1.0 / inertia, 1e-9);
}

// The lift: its platform rises at the motor's 1 m/s, stops at the upper limit, and the
// crate on it rides up and stays on (contacts carry its weight: m g).
TEST(LinearMotor, LiftRisesAtItsSpeedAndStopsAtItsLimit) {
  Scene scene = loadBuiltinScene("lift");
  auto& world = std::get<World<2>>(scene.world);
  const auto& lift = constraintNamed<PrismaticConstraint<2>>(world, "lift");
  const int platform = world.findBody("platform"), crate = world.findBody("crate");
  const double start = lift.translation(world.bodies());
  for (int step = 0; step < 60; ++step) world.step();  // 1 s: at speed by now
  EXPECT_NEAR(world.bodies()[size_t(platform)].linearVelocity.y(), 1.0, 1e-3);
  EXPECT_NEAR(world.bodies()[size_t(crate)].linearVelocity.y(), 1.0, 1e-2);
  for (int step = 0; step < 180; ++step) world.step();  // 4 s: well past the 3 m of travel
  EXPECT_NEAR(start, 0.0, 1e-12);  // the joint holds the platform's centre: x = 0 at the start
  EXPECT_NEAR(lift.translation(world.bodies()), 3.0, 2e-3);
  EXPECT_NEAR(world.bodies()[size_t(platform)].linearVelocity.y(), 0.0, 1e-2);
  // The crate is still standing on the platform: just above it, not through it.
  const double gap = world.bodies()[size_t(crate)].position.y() - 0.4 - (world.bodies()[size_t(platform)].position.y() + 0.1);
  EXPECT_NEAR(gap, 0.0, 0.02);
}

// Springs given as hertz and damping ratio, the three weights of the springs scene:
// undamped, the period is 1 / hertz (the row's effective mass is the weight's mass);
// critically damped, it never passes its rest position.
TEST(Spring, PeriodIsOneOverHertzAndCriticalDampingDoesNotOvershoot) {
  Scene scene = loadBuiltinScene("springs");
  auto& world = std::get<World<2>>(scene.world);
  const int undamped = world.findBody("undamped"), damped = world.findBody("damped"), critical = world.findBody("critical");
  // Rest: hanging 1.5 m + m g / k below the beam, k = m (2 pi)^2 for 1 Hz.
  const double k = 1.0 * std::pow(2.0 * std::numbers::pi, 2.0);
  const double rest = 5.0 - 1.5 - 9.81 / k;
  std::vector<double> upCrossings;  // times the undamped weight passes rest going up
  double previous = world.bodies()[size_t(undamped)].position.y() - rest;
  double criticalLowest = 1e9, dampedLowest = 1e9;
  for (int step = 0; step < 360; ++step) {
    world.step();
    const double now = world.bodies()[size_t(undamped)].position.y() - rest;
    if (previous < 0.0 && now >= 0.0) upCrossings.push_back(world.time() - world.settings().dt * now / (now - previous));
    previous = now;
    criticalLowest = std::min(criticalLowest, world.bodies()[size_t(critical)].position.y() - rest);
    dampedLowest = std::min(dampedLowest, world.bodies()[size_t(damped)].position.y() - rest);
  }
  ASSERT_GE(upCrossings.size(), 4u);
  const double period = (upCrossings.back() - upCrossings.front()) / double(upCrossings.size() - 1);
  EXPECT_NEAR(period, 1.0, 0.02);  // implicit Euler at h omega = 0.1 stretches it slightly
  // Released 0.5 m above rest: critically damped, it approaches from above (within 1 %
  // of the release height: the discrete step); at zeta = 0.2 it overshoots by
  // 0.5 exp(-pi zeta / sqrt(1 - zeta^2)) = 0.26 m.
  EXPECT_GT(criticalLowest, -5e-3);
  // Implicit Euler damps a little of its own (about 15 % over this half period at
  // h omega = 0.1), so the continuous overshoot is an upper bound.
  const double continuousOvershoot = 0.5 * std::exp(-std::numbers::pi * 0.2 / std::sqrt(1.0 - 0.04));
  EXPECT_LT(-dampedLowest, continuousOvershoot);
  EXPECT_GT(-dampedLowest, 0.8 * continuousOvershoot);
}

// The soft row is exactly the implicit Euler step of a spring k = m omega^2 and damper
// c = 2 m zeta omega (Catto 2011): an independent scalar recurrence,
//   (m + h c + h^2 k) v' = m v - h k x - h m g,   x' = x + h v'
// (x the stretch), matches the world's weights to round-off.
TEST(Spring, IsTheImplicitEulerStepOfASpringAndDamper) {
  Scene scene = loadBuiltinScene("springs");
  auto& world = std::get<World<2>>(scene.world);
  const double h = world.settings().dt, g = 9.81, m = 1.0;
  const double omega = 2.0 * std::numbers::pi;
  struct State { int body; double zeta, x, v; };
  std::vector<State> springs = {{world.findBody("undamped"), 0.0, 0, 0}, {world.findBody("damped"), 0.2, 0, 0},
                                {world.findBody("critical"), 1.0, 0, 0}};
  for (State& s : springs) s.x = 5.0 - world.bodies()[size_t(s.body)].position.y() - 1.5;  // stretch, m
  double worst = 0.0;
  for (int step = 0; step < 300; ++step) {
    world.step();
    for (State& s : springs) {
      const double k = m * omega * omega, c = 2.0 * m * s.zeta * omega;
      // Stretch grows downwards: m x'' = m g - k x - c x'.
      s.v = (m * s.v - h * k * s.x + h * m * g) / (m + h * c + h * h * k);
      s.x += h * s.v;
      worst = std::max(worst, std::abs((5.0 - world.bodies()[size_t(s.body)].position.y() - 1.5) - s.x));
    }
  }
  EXPECT_LT(worst, 1e-9);
}

// A weld holds both the point and the angle: a 2D cantilever of 10 welded planks, one
// end static (HARD_CASES 16). A rigid rod does not droop: the direct solver keeps the
// tip within a millimetre; the same planks on hinges hang down. (Gauss-Seidel's droop,
// which falls with iterations, is in the README's table.)
TEST(Weld, CantileverHoldsItsShape) {
  auto build = [](bool welded) {
    auto settings = testing::settingsWith<2>(Eigen::Vector2d(0, -9.81), 1.0 / 60.0, 20, 0.2, true, 4);
    settings.solver.type = "direct";
    World<2> world(settings);
    int previous = testing::addBody<2>(world, "wall", Shape<2>::box(Eigen::Vector2d(0.1, 0.5)), Eigen::Vector2d(-0.1, 0), 0.0);
    for (int i = 0; i < 10; ++i) {
      const int plank = testing::addBody<2>(world, "plank" + std::to_string(i), Shape<2>::box(Eigen::Vector2d(0.25, 0.05)),
                                            Eigen::Vector2d(0.25 + 0.5 * i, 0), 1.0);
      const Eigen::Vector2d joint(0.5 * i, 0);
      const Body<2>& a = world.bodies()[size_t(previous)];
      const Body<2>& b = world.bodies()[size_t(plank)];
      if (welded) {
        world.addConstraint(std::make_unique<WeldConstraint<2>>("weld" + std::to_string(i), world.bodies(), previous, plank,
                                                                a.localPoint(joint), b.localPoint(joint)));
      } else {
        world.addConstraint(std::make_unique<HingeConstraint<2>>("hinge" + std::to_string(i), world.bodies(), previous, plank,
                                                                 a.localPoint(joint), b.localPoint(joint), Eigen::Vector2d::UnitX(),
                                                                 AxisDrive<2>{}));
      }
      previous = plank;
    }
    for (int step = 0; step < 180; ++step) world.step();
    return world.bodies().back().position.y();
  };
  const double weldedTip = build(true), hingedTip = build(false);
  EXPECT_GT(weldedTip, -1e-3);
  EXPECT_LT(hingedTip, -2.0);   // the same planks on hinges hang down
}

// The orientation constraint between links (the tutorial's first further-work item):
// ten planks in a row joined by ball-and-socket joints on their common axis, no gravity,
// the middle one spun about that axis. Point joints on the axis carry no torque about
// it, so without orientation constraints the spin stays in the middle plank, exactly;
// with rigid orientation constraints the row turns as one body, each plank at
// omega0 / 10 (angular momentum about the axis is conserved, I the same for each).
TEST(Orientation, SpreadsATwistAlongTheLinks) {
  auto spin = [](bool oriented) {
    auto settings = testing::settingsWith<3>(Eigen::Vector3d::Zero(), 1.0 / 60.0, 30, 0.2, true, 2);
    settings.solver.type = "direct";
    World<3> world(settings);
    std::vector<int> planks;
    for (int i = 0; i < 10; ++i) {
      planks.push_back(testing::addBody<3>(world, "plank" + std::to_string(i), Shape<3>::box(Eigen::Vector3d(0.2, 0.025, 0.5)),
                                           Eigen::Vector3d(0.4 * i, 0, 0), 2.0));
    }
    for (int i = 0; i + 1 < 10; ++i) {
      world.addConstraint(std::make_unique<BallSocketConstraint<3>>("joint" + std::to_string(i), planks[size_t(i)],
                                                                    planks[size_t(i + 1)], Eigen::Vector3d(0.2, 0, 0),
                                                                    Eigen::Vector3d(-0.2, 0, 0)));
      if (oriented) {
        world.addConstraint(std::make_unique<OrientationConstraint<3>>("twist" + std::to_string(i), world.bodies(),
                                                                       planks[size_t(i)], planks[size_t(i + 1)], 0.0, 0.0));
      }
    }
    world.bodies()[size_t(planks[5])].angularVelocity = Eigen::Vector3d(3.0, 0, 0);
    for (int step = 0; step < 30; ++step) world.step();
    std::vector<double> omega;
    for (int p : planks) omega.push_back(world.bodies()[size_t(p)].angularVelocity.x());
    return omega;
  };
  const std::vector<double> loose = spin(false), oriented = spin(true);
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(loose[size_t(i)], i == 5 ? 3.0 : 0.0) << "plank " << i;
    EXPECT_NEAR(oriented[size_t(i)], 0.3, 1e-6) << "plank " << i;
  }
}

}  // namespace
}  // namespace tether
