// The rope is a maximum-length constraint: slack, it applies no impulse at all (the body
// moves exactly as if there were no rope); taut, it holds; it pulls and never pushes.

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "tests/support/TestWorlds.h"

namespace tether {
namespace {

struct RopeWorld {
  World<2> world;
  int hook, body;
  const Constraint<2>* rope;

  RopeWorld(Eigen::Vector2d gravity, Eigen::Vector2d position, Eigen::Vector2d velocity, double maxLength,
            int substeps = 1, double beta = 0.1)
      : world(testing::settingsWith<2>(gravity, 1.0 / 60.0, 10, beta, true, substeps)) {
    hook = testing::addBody<2>(world, "hook", Shape<2>::point(), {0.0, 0.0}, 0.0);
    body = testing::addBody<2>(world, "worm", Shape<2>::sphere(0.2), position, 2.0);
    world.bodies()[body].linearVelocity = velocity;
    rope = &world.addConstraint(std::make_unique<RopeConstraint<2>>(
        "rope", hook, body, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), maxLength));
  }
  const Body<2>& worm() const { return world.bodies()[body]; }
  double distance() const { return worm().position.norm(); }
};

TEST(Rope, SlackRopeDoesNotPull) {
  // Moving sideways from (1, 0) at 1 m/s with a 2 m rope: slack until t = sqrt(3) s.
  RopeWorld r({0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}, 2.0);
  for (int i = 1; i <= 90; ++i) {  // 1.5 s
    r.world.step();
    EXPECT_EQ(r.rope->lastStepImpulse()[0], 0.0) << "step " << i;
    EXPECT_EQ(r.worm().linearVelocity, Eigen::Vector2d(0.0, 1.0));
  }
  EXPECT_NEAR(r.worm().position.y(), 1.5, 1e-12);
  EXPECT_EQ(r.worm().position.x(), 1.0);
}

TEST(Rope, SlackRopeLetsABodyFallFreely) {
  // Hanging 1 m below the hook on a 3 m rope: free fall, y(t) as semi-implicit Euler
  // gives it exactly, y_n = y0 - g h^2 n (n + 1) / 2, until the rope is taut.
  const double g = 9.81, h = 1.0 / 60.0;
  RopeWorld r({0.0, -g}, {0.0, -1.0}, {0.0, 0.0}, 3.0);
  for (int n = 1; n <= 20; ++n) {  // falls 0.57 m of its 2 m of slack
    r.world.step();
    EXPECT_NEAR(r.worm().position.y(), -1.0 - g * h * h * n * (n + 1) / 2.0, 1e-12);
    EXPECT_EQ(r.rope->lastStepImpulse()[0], 0.0);
  }
}

TEST(Rope, TautRopeHoldsAHangingBody) {
  const double g = 9.81, mass = 2.0, dt = 1.0 / 60.0;
  RopeWorld r({0.0, -g}, {0.0, -2.0}, {0.0, 0.0}, 2.0);
  for (int i = 0; i < 300; ++i) {
    r.world.step();
    EXPECT_LE(r.distance(), 2.0 + 1e-9);
  }
  EXPECT_NEAR(r.worm().position.y(), -2.0, 1e-6);
  // Each step the rope's impulse cancels gravity's m g dt; it pulls (lambda < 0).
  EXPECT_NEAR(r.rope->lastStepImpulse()[0], -mass * g * dt, 1e-9);
}

// The worst stretch d - L over 10 s of a body that falls, is caught, and swings.
double worstStretchOfASwing(int substeps, double beta) {
  RopeWorld r({0.0, -9.81}, {1.0, -0.5}, {2.0, 0.0}, 3.0, substeps, beta);
  bool wasTaut = false;
  double worst = 0.0;
  for (int i = 0; i < 600; ++i) {
    r.world.step();
    EXPECT_LE(r.rope->lastStepImpulse()[0], 0.0) << "a rope pushed at step " << i;
    worst = std::max(worst, r.distance() - 3.0);
    wasTaut = wasTaut || r.rope->lastStepImpulse()[0] < 0.0;
  }
  EXPECT_TRUE(wasTaut);
  return worst;
}

TEST(Rope, RopeCatchesAFallingBodyAndNeverPushes) {
  // Each substep moves the body along the tangent, stretching the rope by about
  // (h v)^2 / (2 L); Baumgarte removes the fraction beta of it per substep. At 60 Hz with
  // beta 0.1 that settles near 1 cm at 5 m/s; four substeps and beta 0.2 keep it under
  // the millimetre the ninja rope allows (HARD_CASES 8).
  const double oneStep = worstStretchOfASwing(1, 0.1);
  const double substepped = worstStretchOfASwing(4, 0.2);
  EXPECT_LT(oneStep, 0.03);
  EXPECT_LT(substepped, 1e-3);
  EXPECT_LT(substepped, 0.1 * oneStep);
}

TEST(Rope, TautRopeLetsTheBodyMoveInward) {
  // At full length but moving towards the hook: the rope goes slack, no impulse.
  RopeWorld r({0.0, 0.0}, {2.0, 0.0}, {-1.0, 0.0}, 2.0);
  r.world.step();
  EXPECT_EQ(r.rope->lastStepImpulse()[0], 0.0);
  EXPECT_EQ(r.worm().linearVelocity, Eigen::Vector2d(-1.0, 0.0));
}

}  // namespace
}  // namespace tether
