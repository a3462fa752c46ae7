// The ninja rope demo replayed headless from its scene's timeline (fire, reel in,
// swing, wrap, unwrap, pay out, release), checked against what a rope is: never longer
// than its length, pulling nothing while slack, bending round a corner it swings past,
// and after release a body in free flight, on the analytic parabola.

#include <gtest/gtest.h>

#include <cmath>

#include "physics/collision/RayCast.h"
#include "physics/demos/NinjaRope.h"
#include "tests/support/SceneFiles.h"
#include "tests/support/TestWorlds.h"

namespace tether {
namespace {

using Vec = Eigen::Vector2d;

TEST(NinjaRope, ReplaysASwingFromItsTimeline) {
  Scene scene = testing::loadBuiltinScene("ninja_rope");
  auto& world = std::get<World<2>>(scene.world);
  NinjaRope* found = findNinjaRope(world);
  ASSERT_NE(found, nullptr);
  NinjaRope& rope = *found;
  const int worm = rope.worm();
  const double dt = world.settings().dt;
  const Vec g = world.settings().gravity;

  double worstStretch = 0.0;
  int slackSteps = 0, wrappedSteps = 0;
  bool wasAttached = false, released = false;
  Vec releasePosition = Vec::Zero(), releaseVelocity = Vec::Zero();
  double releaseTime = 0.0, worstFlightError = 0.0, flightChecked = 0.0;
  int maxPivots = 0;
  for (int step = 0; step < int(7.0 / dt); ++step) {
    const Body<2>& w = world.bodies()[size_t(worm)];
    // Slack by a margin at the start of the step, and no reel-in during it: the rope
    // must pull nothing.
    const bool slackBefore = rope.attached() && (w.position - rope.pivots().back()).norm() < rope.freeLength() - 0.01;
    world.step();
    if (rope.attached()) {
      const double distance = (w.position - rope.pivots().back()).norm();
      worstStretch = std::max(worstStretch, distance - rope.freeLength());
      maxPivots = std::max(maxPivots, int(rope.pivots().size()));
      if (rope.pivots().size() > 1) ++wrappedSteps;
      if (slackBefore && distance < rope.freeLength() - 0.01) {
        ++slackSteps;
        EXPECT_EQ(rope.rope().lastStepImpulse()[0], 0.0) << "a slack rope pulled at t = " << world.time();
      }
    }
    if (wasAttached && !rope.attached() && !released) {
      // Released at the start of this step: the state it was released with is the
      // state before the step, which the flight starts from.
      released = true;
      releaseTime = world.time() - dt;
    }
    wasAttached = rope.attached();
    if (released && world.time() - releaseTime <= 0.5 + 1e-9) {
      const double t = world.time() - releaseTime;
      const Vec expected = releasePosition + releaseVelocity * t + 0.5 * g * t * t;
      worstFlightError = std::max(worstFlightError, (w.position - expected).norm());
      flightChecked = t;
    }
    if (!released) {
      releasePosition = w.position;
      releaseVelocity = w.linearVelocity;
    }
  }
  EXPECT_LT(worstStretch, 1e-3);
  EXPECT_GT(slackSteps, 5) << "the timeline pays out rope: some steps must be slack";
  EXPECT_GE(rope.wrapsMade(), 1);
  EXPECT_GE(rope.unwrapsMade(), 1);
  EXPECT_GT(wrappedSteps, 5);
  EXPECT_EQ(maxPivots, 2);
  ASSERT_TRUE(released);
  EXPECT_NEAR(flightChecked, 0.5, dt);
  EXPECT_LT(worstFlightError, 0.01);
  std::printf("ninja rope: stretch %.2e m, slack steps %d, wraps %d, unwraps %d, flight error %.2e m over %.2f s\n",
              worstStretch, slackSteps, rope.wrapsMade(), rope.unwrapsMade(), worstFlightError, flightChecked);
}

// A rope around one corner: a worm on a taut rope from a hook swings under a box whose
// corner sits in its path; the rope bends at the corner (the new pivot is the corner,
// within the 1 mm offset) with its whole length kept, and unbends on the swing back.
TEST(NinjaRope, WrapsAroundACornerAndUnwraps) {
  WorldSettings<2> settings = testing::settingsWith<2>(Vec(0, -9.81), 1.0 / 60.0, 8, 0.2, true, 8);
  settings.solver.type = "position-projection";
  World<2> world(settings);
  testing::addBody<2>(world, "ceiling", Shape<2>::box(Vec(2, 0.2)), Vec(0, 5.2), 0.0);
  testing::addBody<2>(world, "block", Shape<2>::box(Vec(0.25, 0.25)), Vec(1.45, 3.25), 0.0);  // corner at (1.2, 3)
  const int worm = testing::addBody<2>(world, "worm", Shape<2>::sphere(0.1), Vec(-3, 1), 1.0);
  NinjaRopeSettings rope;
  rope.worm = "worm";
  rope.maxLength = 10;
  auto& controller = dynamic_cast<NinjaRope&>(world.addController(std::make_unique<NinjaRope>(world, rope)));
  ASSERT_TRUE(controller.fire(world, Vec(3, 4)));  // hits the ceiling's underside at (0, 5)
  EXPECT_NEAR(controller.pivots()[0].x(), 0.0, 1e-9);
  EXPECT_NEAR(controller.pivots()[0].y(), 5.0 - NinjaRope::cornerOffset, 1e-9);
  const double length = controller.length();
  EXPECT_NEAR(length, 5.0, 1e-3);
  bool wrapped = false;
  for (int step = 0; step < 240 && controller.unwrapsMade() == 0; ++step) {
    world.step();
    if (controller.pivots().size() == 2 && !wrapped) {
      wrapped = true;
      EXPECT_NEAR((controller.pivots()[1] - Vec(1.2, 3.0)).norm(), 0.0, 2e-3);
      // The rope's length is kept, up to what the worm moved past the corner's line in
      // the wrapping step (a few millimetres).
      EXPECT_NEAR(controller.length(), length, 5e-3);
    }
  }
  EXPECT_TRUE(wrapped);
  EXPECT_EQ(controller.unwrapsMade(), 1);
  EXPECT_EQ(controller.pivots().size(), 1u);
  EXPECT_NEAR(controller.length(), length, 5e-3);
  (void)worm;
}

TEST(NinjaRope, FiringAtNothingDoesNotAttach) {
  World<2> world(testing::settingsWith<2>(Vec(0, -9.81), 1.0 / 60.0, 8));
  testing::addBody<2>(world, "ceiling", Shape<2>::box(Vec(2, 0.2)), Vec(0, 5.2), 0.0);
  testing::addBody<2>(world, "worm", Shape<2>::sphere(0.1), Vec(0, 0), 1.0);
  NinjaRopeSettings rope;
  rope.worm = "worm";
  rope.maxLength = 4;  // the ceiling is 5 m away: out of reach
  auto& controller = dynamic_cast<NinjaRope&>(world.addController(std::make_unique<NinjaRope>(world, rope)));
  EXPECT_FALSE(controller.fire(world, Vec(0, 1)));
  EXPECT_FALSE(controller.fire(world, Vec(0, -1)));  // nothing below
  EXPECT_FALSE(controller.attached());
  for (int step = 0; step < 30; ++step) world.step();
  EXPECT_EQ(controller.rope().lastStepImpulse()[0], 0.0);
}

// Ray casts against each shape, with hand-computed answers.
TEST(RayCast, HitsBoxesSpheresAndPlanesWhereGeometrySays) {
  std::vector<Body<2>> bodies(3);
  bodies[0].shape = Shape<2>::box(Vec(1, 0.5));
  bodies[0].position = Vec(5, 0);
  bodies[0].rotation = 0.5 * 3.14159265358979323846;  // turned 90 degrees: 1 wide, 2 tall
  bodies[1].shape = Shape<2>::sphere(1.0);
  bodies[1].position = Vec(0, 5);
  bodies[2].shape = Shape<2>::plane(Vec(0, 1));
  bodies[2].position = Vec(0, -2);
  const auto box = rayCast<2>(bodies, Vec::Zero(), Vec(1, 0), 100.0);
  ASSERT_TRUE(box);
  EXPECT_EQ(box->body, 0);
  EXPECT_NEAR(box->distance, 4.5, 1e-12);
  EXPECT_NEAR(box->normal.x(), -1.0, 1e-12);
  const auto sphere = rayCast<2>(bodies, Vec::Zero(), Vec(0, 1), 100.0);
  ASSERT_TRUE(sphere);
  EXPECT_NEAR(sphere->distance, 4.0, 1e-12);
  const auto plane = rayCast<2>(bodies, Vec::Zero(), Vec(0.6, -0.8), 100.0);
  ASSERT_TRUE(plane);
  EXPECT_EQ(plane->body, 2);
  EXPECT_NEAR(plane->distance, 2.5, 1e-12);
  EXPECT_FALSE(rayCast<2>(bodies, Vec::Zero(), Vec(1, 0), 4.0));  // out of reach
}

}  // namespace
}  // namespace tether
