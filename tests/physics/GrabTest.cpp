// The mouse grab (MouseConstraint, Grab) against what it means, under every solver: a
// free body is pulled to the cursor and rests there (without gravity on it to 1e-6 m;
// with gravity, at the static deflection m g / k of its spring); the force it applies,
// lambda over the step's duration, never exceeds its maximum; a grab away from the centre
// of a 2D and a 3D body brings that point to the cursor; and removing it leaves the world
// as it was without it: row count, the other rows, their warm-start impulses, collisions.
// It also prints the numbers it measures.

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdint>

#include "physics/constraints/RopeConstraint.h"
#include "physics/demos/Grab.h"
#include "physics/solvers/SolverFactory.h"
#include "tests/support/TestWorlds.h"

namespace tether {
namespace {

using testing::addBody;
using testing::settingsWith;

template <int D>
WorldSettings<D> settingsFor(const std::string& solver, typename Space<D>::Vec gravity, int substeps = 1) {
  auto settings = settingsWith<D>(gravity, 1.0 / 60.0, 8, 0.1, true, substeps);
  settings.solver.type = solver;
  return settings;
}

// The grabbed point's offset from the target, and its speed.
template <int D>
struct GrabError {
  double distance = 0.0, speed = 0.0;
};

template <int D>
GrabError<D> grabError(const World<D>& world, const MouseConstraint<D>& mouse) {
  using S = Space<D>;
  const Body<D>& body = world.bodies()[size_t(mouse.bodyB())];
  const typename S::Vec arm = body.arm(mouse.anchorB());
  const typename S::Vec velocity = body.linearVelocity + S::cross(body.angularVelocity, arm);
  return {(body.position + arm - mouse.target()).norm(), velocity.norm()};
}

// A 1 kg box at rest, no gravity, grabbed at its centre and pulled 3.6 m away (5 Hz,
// damping ratio 1, at most 20 N): after 6 s its centre is on the cursor within 1e-6 m,
// at rest. In 2D and in 3D.
template <int D>
GrabError<D> pullToTheCursor(const std::string& solver) {
  using Vec = typename Space<D>::Vec;
  World<D> world(settingsFor<D>(solver, Vec::Zero()));
  const int box = addBody<D>(world, "box", Shape<D>::box(Vec::Constant(0.25)), Vec::Zero(), 1.0);
  Grab<D> grab(world);
  EXPECT_TRUE(grab.grab(world, box, Vec::Zero(), 20.0, 5.0, 1.0));
  Vec target = Vec::Zero();
  target[0] = 3.0;
  target[1] = 2.0;
  grab.moveTo(world, target);
  for (int step = 0; step < 360; ++step) world.step();
  return grabError(world, *grab.constraint(world));
}

TEST(Grab, PullsAFreeBodyToTheCursorAndRestsThere) {
  std::printf("grab, no gravity: 1 kg pulled 3.6 m (5 Hz, zeta 1, 20 N), after 6 s: |pB - target|, speed\n");
  for (const std::string& solver : availableSolvers()) {
    const GrabError<2> e2 = pullToTheCursor<2>(solver);
    const GrabError<3> e3 = pullToTheCursor<3>(solver);
    std::printf("  %-20s 2D %.2g m, %.2g m/s; 3D %.2g m, %.2g m/s\n", solver.c_str(), e2.distance, e2.speed,
                e3.distance, e3.speed);
    EXPECT_LT(e2.distance, 1e-6) << solver;
    EXPECT_LT(e2.speed, 1e-6) << solver;
    EXPECT_LT(e3.distance, 1e-6) << solver;
    EXPECT_LT(e3.speed, 1e-6) << solver;
  }
}

// With gravity, a body hanging on the grab's spring carries its weight on it: lambda =
// k C h = m g h, so it rests m g / k below the cursor (2 kg on 400 N/m, critically
// damped: 4.905 cm), in 2D and in 3D.
template <int D>
void hangsAtTheStaticDeflection(const std::string& solver) {
  using Vec = typename Space<D>::Vec;
  const double mass = 2.0, k = 400.0, g = 9.81;
  Vec gravity = Vec::Zero();
  gravity[1] = -g;
  World<D> world(settingsFor<D>(solver, gravity));
  const int body = addBody<D>(world, "weight", Shape<D>::sphere(0.1), Vec::Zero(), mass);
  Grab<D> grab(world);
  GrabSettings settings;
  settings.maxForce = 100.0;
  settings.spring = SpringStiffness{0.0, 0.0, k, 2.0 * std::sqrt(k * mass)};
  ASSERT_TRUE(grab.grab(world, body, Vec::Zero(), settings));
  for (int step = 0; step < 600; ++step) world.step();
  const Vec deflection = world.bodies()[size_t(body)].position - grab.constraint(world)->target();
  const double expected = mass * g / k;
  std::printf("  %-20s %dD: deflection %.10f m (m g / k = %.10f), off by %.2g m\n", solver.c_str(), D, -deflection[1],
              expected, std::abs(-deflection[1] - expected));
  EXPECT_NEAR(-deflection[1], expected, 1e-9) << solver << " " << D << "D";
  EXPECT_NEAR(deflection[0], 0.0, 1e-12) << solver;
  EXPECT_LT(world.bodies()[size_t(body)].linearVelocity.norm(), 1e-9) << solver;
}

TEST(Grab, HangsAtTheStaticDeflectionOfItsSpring) {
  std::printf("grab with gravity: 2 kg on 400 N/m, critically damped, after 10 s\n");
  for (const std::string& solver : availableSolvers()) {
    hangsAtTheStaticDeflection<2>(solver);
    hangsAtTheStaticDeflection<3>(solver);
  }
}

// A 500 kg crate grabbed at a corner and pulled at most 200 N towards a cursor 30 m away
// along a diagonal, under gravity (it falls: the grab cannot hold it). Every step, the
// force the grab applied, |sum of lambda over the step's substeps| / dt, stays within
// 200 N (to round-off), and it reaches it. Every solver, with 1 and 4 substeps.
template <int D>
double largestGrabForce(const std::string& solver, int substeps) {
  using Vec = typename Space<D>::Vec;
  const double maxForce = 200.0;
  Vec gravity = Vec::Zero();
  gravity[1] = -9.81;
  World<D> world(settingsFor<D>(solver, gravity, substeps));
  const int crate = addBody<D>(world, "crate", Shape<D>::box(Vec::Constant(0.5)), Vec::Zero(), 500.0);
  Grab<D> grab(world);
  if (!grab.grab(world, crate, Vec::Constant(0.5), maxForce, 2.0, 0.7)) return 0.0;
  grab.moveTo(world, Vec::Constant(30.0 / std::sqrt(double(D))));
  double largest = 0.0;
  for (int step = 0; step < 300; ++step) {
    world.step();
    const auto& impulse = grab.constraint(world)->lastStepImpulse();
    double sum = 0.0;
    for (int k = 0; k < D; ++k) sum += impulse[size_t(k)] * impulse[size_t(k)];
    const double force = std::sqrt(sum) / world.settings().dt;
    EXPECT_LE(force, maxForce * (1.0 + 1e-12)) << solver << " " << D << "D, step " << step + 1;
    largest = std::max(largest, force);
  }
  return largest;
}

TEST(Grab, NeverPullsHarderThanItsMaximumForce) {
  std::printf("grab on a 500 kg crate, at most 200 N, 300 steps: largest force per step\n");
  for (const std::string& solver : availableSolvers()) {
    for (int substeps : {1, 4}) {
      const double f2 = largestGrabForce<2>(solver, substeps), f3 = largestGrabForce<3>(solver, substeps);
      std::printf("  %-20s %d substep(s): 2D %.12f N, 3D %.12f N\n", solver.c_str(), substeps, f2, f3);
      // Along the diagonal every row saturates at F / sqrt(D): the whole force is F.
      EXPECT_GT(f2, 200.0 * (1.0 - 1e-9)) << solver;
      EXPECT_GT(f3, 200.0 * (1.0 - 1e-9)) << solver;
    }
  }
}

// A grab away from the centre: a 3 kg plank (2D) and box (3D) grabbed at a corner,
// hanging under gravity on a spring of 300 N/m (critically damped), the bodies' spin
// damped (8 /s) so that they come to rest. At rest the corner hangs m g / k below the
// cursor (9.81 cm) and the centre of mass straight below the corner: the grab turned the
// body. (The tutorial's loop has no angular terms: the body hangs without turning.)
template <int D>
void hangsFromACorner(const std::string& solver) {
  using Vec = typename Space<D>::Vec;
  const double mass = 3.0, k = 300.0;
  Vec gravity = Vec::Zero();
  gravity[1] = -9.81;
  World<D> world(settingsFor<D>(solver, gravity));
  Vec halfExtents = Vec::Constant(0.2);
  halfExtents[0] = 0.6;
  const int body = addBody<D>(world, "plank", Shape<D>::box(halfExtents), Vec::Zero(), mass);
  world.bodies()[size_t(body)].angularDamping = 8.0;
  const auto rotationBefore = world.bodies()[size_t(body)].rotation;
  Grab<D> grab(world);
  GrabSettings settings;
  settings.maxForce = 200.0;
  settings.spring = SpringStiffness{0.0, 0.0, k, 2.0 * std::sqrt(k * mass)};
  ASSERT_TRUE(grab.grab(world, body, halfExtents, settings));  // the corner (x, y, z > 0)
  Vec target = halfExtents;
  target[1] += 2.0;
  grab.moveTo(world, target);
  for (int step = 0; step < 1800; ++step) world.step();
  const Body<D>& b = world.bodies()[size_t(body)];
  const MouseConstraint<D>& mouse = *grab.constraint(world);
  const Vec corner = b.worldPoint(mouse.anchorB());
  const Vec deflection = mouse.target() - corner;
  Vec hang = b.position - corner;
  const double below = -hang[1];
  hang[1] = 0.0;
  std::printf("  %-20s %dD: corner %.12f m below the cursor (m g / k = %.12f), centre %.2g m off the vertical\n",
              solver.c_str(), D, deflection[1], mass * 9.81 / k, hang.norm());
  EXPECT_NEAR(deflection[1], mass * 9.81 / k, 1e-9) << solver << " " << D << "D";
  if (solver == "tutorial") {
    EXPECT_EQ(b.rotation, rotationBefore) << D << "D";
  } else {
    EXPECT_LT(hang.norm(), 1e-6) << solver << " " << D << "D";
    EXPECT_GT(below, 0.6) << solver << " " << D << "D";  // the centre hangs below the corner
  }
}

TEST(Grab, HangsA2DAndA3DBodyFromTheCornerItHolds) {
  std::printf("grab at a corner of a 3 kg plank, 300 N/m, after 30 s\n");
  for (const std::string& solver : availableSolvers()) {
    hangsFromACorner<2>(solver);
    hangsFromACorner<3>(solver);
  }
}

// Every row's numbers, bit for bit.
template <int D>
bool sameRow(const Row<D>& a, const Row<D>& b) {
  auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  return a.bodyA == b.bodyA && a.bodyB == b.bodyB && bits(a.C) == bits(b.C) && bits(a.bias) == bits(b.bias) &&
         bits(a.lambda) == bits(b.lambda) && bits(a.effectiveMass) == bits(b.effectiveMass) &&
         bits(a.lower) == bits(b.lower) && bits(a.upper) == bits(b.upper) && a.linearA == b.linearA &&
         a.linearB == b.linearB;
}

// A hanging chain grabbed at its 5th link, pulled sideways for 30 steps, let go: the
// world has as many rows as before the grab, and every other row and warm-start impulse
// is the one it had just before the release.
TEST(Grab, RemovingItRestoresTheRowsAndLeavesTheOthersAsTheyWere) {
  World<2> world = testing::hangingChain<2>(10, 0.5, 1.0, settingsWith<2>({0.0, -9.81}, 1.0 / 60.0, 8));
  Grab<2> grab(world);
  for (int step = 0; step < 20; ++step) world.step();
  const size_t rowsWithout = world.rows().size();
  const int link5 = world.findBody("link5");
  ASSERT_TRUE(grab.grab(world, link5, world.bodies()[size_t(link5)].position, 500.0, 4.0, 0.7));
  EXPECT_EQ(world.rows().size(), rowsWithout + 2);  // blank rows for the grab until the next step
  grab.moveTo(world, world.bodies()[size_t(link5)].position + Eigen::Vector2d(1.0, 0.5));
  for (int step = 0; step < 30; ++step) world.step();
  ASSERT_EQ(world.rows().size(), rowsWithout + 2);
  EXPECT_EQ(world.constraintOfRow(int(rowsWithout)).name(), "grab");
  EXPECT_NE(world.constraints().back()->lastStepImpulse()[0], 0.0);  // it pulled

  const std::vector<Row<2>> rowsBefore(world.rows().begin(), world.rows().begin() + long(rowsWithout));
  std::vector<std::array<double, 8>> warmBefore;
  for (size_t c = 0; c + 1 < world.constraints().size(); ++c) warmBefore.push_back(world.constraints()[c]->accumulatedImpulse());
  grab.release(world);
  EXPECT_FALSE(grab.holding(world));
  ASSERT_EQ(world.rows().size(), rowsWithout);
  ASSERT_EQ(world.constraints().size(), warmBefore.size());
  for (size_t r = 0; r < rowsWithout; ++r) EXPECT_TRUE(sameRow(world.rows()[r], rowsBefore[r])) << "row " << r;
  for (size_t c = 0; c < warmBefore.size(); ++c) {
    EXPECT_EQ(world.constraints()[c]->accumulatedImpulse(), warmBefore[c]) << world.constraints()[c]->name();
    EXPECT_EQ(world.rowOffset(int(c)), int(c));
  }
}

// A grab made and let go between the same two steps changes nothing: the world steps on
// bit for bit as a twin that never had one. Two crates on the ground, joined by a rope
// (so the joined pairs count), one of them grabbed and let go.
TEST(Grab, AGrabLetGoAtOnceLeavesNoTrace) {
  auto settings = settingsWith<2>({0.0, -9.81}, 1.0 / 60.0, 8);
  settings.contacts = true;
  auto build = [&] {
    World<2> world(settings);
    addBody<2>(world, "ground", Shape<2>::box({5.0, 0.5}), {0.0, -0.5}, 0.0);
    const int a = addBody<2>(world, "a", Shape<2>::box({0.3, 0.3}), {-0.2, 0.4}, 2.0);
    const int b = addBody<2>(world, "b", Shape<2>::box({0.3, 0.3}), {0.35, 0.35}, 2.0);  // 5 cm into a
    world.addConstraint(std::make_unique<RopeConstraint<2>>("rope", a, b, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), 1.0));
    return world;
  };
  World<2> grabbed = build(), twin = build();
  Grab<2> grab(grabbed), unused(twin);
  for (int step = 0; step < 60; ++step) {
    if (step == 10) {
      ASSERT_TRUE(grab.grab(grabbed, grabbed.findBody("a"), grabbed.bodies()[1].position, 100.0, 5.0, 0.7));
      grab.release(grabbed);
    }
    grabbed.step();
    twin.step();
  }
  for (size_t b = 0; b < twin.bodies().size(); ++b) {
    EXPECT_EQ(grabbed.bodies()[b].position, twin.bodies()[b].position) << twin.bodies()[b].name;
    EXPECT_EQ(grabbed.bodies()[b].linearVelocity, twin.bodies()[b].linearVelocity) << twin.bodies()[b].name;
  }
  ASSERT_EQ(grabbed.contacts().size(), twin.contacts().size());
  EXPECT_FALSE(twin.contacts().empty());  // the crates stand on the ground
  for (const auto& contact : twin.contacts()) EXPECT_EQ(contact->bodyA() * contact->bodyB(), 0);  // not a with b
}

// Removing a rod between two overlapping circles lets them collide again; while a
// second rod still joins them, they do not.
TEST(World, RemovingAConstraintLetsItsBodiesCollideAgain) {
  auto settings = settingsWith<2>({0.0, 0.0}, 1.0 / 60.0, 8);
  settings.contacts = true;
  World<2> world(settings);
  const int a = addBody<2>(world, "a", Shape<2>::sphere(0.5), {0.0, 0.0}, 1.0);
  const int b = addBody<2>(world, "b", Shape<2>::sphere(0.5), {0.8, 0.0}, 1.0);
  testing::addRod<2>(world, a, b, 0.8);
  testing::addRod<2>(world, a, b, 0.8);
  world.step();
  EXPECT_TRUE(world.contacts().empty());
  world.removeConstraint(*world.constraints()[0]);
  world.step();
  EXPECT_TRUE(world.contacts().empty());  // rod2 still joins them
  EXPECT_EQ(world.rowOffset(0), 0);
  world.removeConstraint(*world.constraints()[0]);
  world.step();
  EXPECT_FALSE(world.contacts().empty());
  EXPECT_EQ(world.rows().size(), world.contacts().size() * 2);
}

TEST(World, RemovesConstraintsOnlyBetweenStepsAndOnlyItsOwn) {
  World<2> world = testing::hangingChain<2>(3, 0.5, 1.0, settingsWith<2>({0.0, -9.81}, 1.0 / 60.0, 4));
  World<2> other = testing::hangingChain<2>(3, 0.5, 1.0, settingsWith<2>({0.0, -9.81}, 1.0 / 60.0, 4));
  EXPECT_THROW(world.removeConstraint(*other.constraints()[0]), std::invalid_argument);
  world.advancePhase();
  EXPECT_THROW(world.removeConstraint(*world.constraints()[0]), std::logic_error);
  Grab<2> grab(other);
  EXPECT_FALSE(grab.grab(other, other.findBody("pin"), Eigen::Vector2d::Zero(), 10.0, 5.0, 0.7));  // static
  EXPECT_FALSE(grab.grab(other, 99, Eigen::Vector2d::Zero(), 10.0, 5.0, 0.7));
  EXPECT_THROW(grab.grab(other, 1, Eigen::Vector2d::Zero(), -1.0, 5.0, 0.7), std::invalid_argument);
  EXPECT_THROW(grab.grab(other, 1, Eigen::Vector2d::Zero(), 10.0, 0.0, 0.7), std::invalid_argument);
  EXPECT_FALSE(grab.holding(other));
  Grab<2> again(other);  // a second Grab finds the helper body the first one made
  EXPECT_EQ(again.helperBody(), grab.helperBody());
}

// A saved state leaves the grab out (it is the user's hand); restoring it lets go, and
// the world steps on bit for bit as the one that was saved.
TEST(Grab, IsNotPartOfASavedStateAndARestoreLetsGo) {
  World<3> world = testing::hangingChain<3>(5, 0.5, 1.0, settingsWith<3>({0.0, -9.81, 0.0}, 1.0 / 60.0, 8));
  Grab<3> grab(world);
  for (int step = 0; step < 10; ++step) world.step();
  const WorldState<3> saved = world.saveState();
  World<3> twin = testing::hangingChain<3>(5, 0.5, 1.0, settingsWith<3>({0.0, -9.81, 0.0}, 1.0 / 60.0, 8));
  Grab<3> twinGrab(twin);
  twin.restoreState(saved);

  ASSERT_TRUE(grab.grab(world, 3, world.bodies()[3].position, 100.0, 5.0, 0.7));
  grab.moveTo(world, Eigen::Vector3d(1.0, -1.0, 0.5));
  for (int step = 0; step < 5; ++step) world.step();
  EXPECT_EQ(world.saveState().constraints.size(), saved.constraints.size());
  world.restoreState(saved);
  EXPECT_FALSE(grab.holding(world));
  EXPECT_EQ(world.constraints().size(), saved.constraints.size());
  for (int step = 0; step < 20; ++step) {
    world.step();
    twin.step();
  }
  for (size_t b = 0; b < world.bodies().size(); ++b) {
    EXPECT_EQ(world.bodies()[b].position, twin.bodies()[b].position);
    EXPECT_EQ(world.bodies()[b].linearVelocity, twin.bodies()[b].linearVelocity);
  }
}

}  // namespace
}  // namespace tether
