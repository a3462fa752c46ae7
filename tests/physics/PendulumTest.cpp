// A rigid-rod pendulum against the exact large-amplitude period
//   T = 4 sqrt(L / g) K(sin(theta0 / 2)),
// with K the complete elliptic integral of the first kind, K(k) = pi / (2 AGM(1, sqrt(1 - k^2))).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "tests/support/TestWorlds.h"

namespace tether {
namespace {

double arithmeticGeometricMean(double a, double b) {
  while (std::abs(a - b) > 1e-15 * a) {
    const double mean = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = mean;
  }
  return a;
}

double exactPeriod(double length, double g, double theta0) {
  const double k = std::sin(theta0 / 2.0);
  const double K = std::numbers::pi / (2.0 * arithmeticGeometricMean(1.0, std::sqrt(1.0 - k * k)));
  return 4.0 * std::sqrt(length / g) * K;
}

// Mean time between the bob's successive crossings of the vertical moving in +x,
// interpolated linearly within the step.
double simulatedPeriod(double theta0, double dt, int periods) {
  const double L = 1.0, g = 9.81;
  World<2> world(testing::settingsWith<2>({0.0, -g}, dt, 10));
  const int pivot = testing::addBody<2>(world, "pivot", Shape<2>::point(), {0.0, 0.0}, 0.0);
  const int bob = testing::addBody<2>(world, "bob", Shape<2>::point(),
                                      {L * std::sin(theta0), -L * std::cos(theta0)}, 1.0);
  testing::addRod(world, pivot, bob, L);

  std::vector<double> crossings;
  double previousX = world.bodies()[bob].position.x();
  const long maxSteps = long(periods * 2.0 * exactPeriod(L, g, theta0) / dt);
  for (long i = 0; i < maxSteps && int(crossings.size()) <= periods; ++i) {
    world.step();
    const double x = world.bodies()[bob].position.x();
    if (previousX < 0.0 && x >= 0.0) {
      crossings.push_back(world.time() - dt * x / (x - previousX));
    }
    previousX = x;
  }
  EXPECT_EQ(int(crossings.size()), periods + 1);
  return (crossings.back() - crossings.front()) / double(crossings.size() - 1);
}

TEST(Pendulum, PeriodAt10DegreesMatchesExactPeriod) {
  const double theta0 = 10.0 * std::numbers::pi / 180.0;
  const double exact = exactPeriod(1.0, 9.81, theta0);
  EXPECT_NEAR(simulatedPeriod(theta0, 1.0 / 600.0, 5), exact, 3e-4 * exact);
}

TEST(Pendulum, PeriodAt90DegreesMatchesExactPeriod) {
  const double theta0 = 90.0 * std::numbers::pi / 180.0;
  const double exact = exactPeriod(1.0, 9.81, theta0);
  // The large-amplitude period is 18% longer than the small-angle 2 pi sqrt(L/g): a
  // solver that got the small-angle answer would fail here.
  ASSERT_GT(exact, 1.17 * 2.0 * std::numbers::pi * std::sqrt(1.0 / 9.81));
  EXPECT_NEAR(simulatedPeriod(theta0, 1.0 / 600.0, 5), exact, 3e-4 * exact);
}

TEST(Pendulum, PeriodErrorShrinksWithTheStep) {
  const double theta0 = 90.0 * std::numbers::pi / 180.0;
  const double exact = exactPeriod(1.0, 9.81, theta0);
  const double coarse = std::abs(simulatedPeriod(theta0, 1.0 / 60.0, 3) - exact);
  const double fine = std::abs(simulatedPeriod(theta0, 1.0 / 960.0, 3) - exact);
  EXPECT_LT(fine, coarse);
}

}  // namespace
}  // namespace tether
