// The tutorial's rope bridge (BridgeConstraintTest, its own numbers, from the built-in
// scene file) settles, with its damping, into the exact discrete catenary: point masses
// m on rigid rods of length L between two fixed points a span S apart. At rest the
// horizontal tension H is the same in every rod, and the vertical tension grows by m g
// across each mass, so with phi_i the angle of rod i above the horizontal (negative
// where it slopes down):
//   tan(phi_i) = tan(phi_0) + i m g / H,   tan(phi_0) = -N m g / (2 H)   (symmetry)
// and H is the root of  sum_i L cos(phi_i) = S.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "physics/world/Measures.h"
#include "tests/support/SceneFiles.h"

namespace tether {
namespace {

struct Catenary {
  double horizontalTension;
  std::vector<Eigen::Vector2d> nodes;  // relative to the first fixed point; x along the span
};

Catenary exactDiscreteCatenary(int masses, double weight, double rodLength, double span) {
  auto tangents = [&](double H) {
    std::vector<double> t(size_t(masses + 1));
    for (int i = 0; i <= masses; ++i) t[size_t(i)] = -masses * weight / (2 * H) + i * weight / H;
    return t;
  };
  auto horizontalReach = [&](double H) {
    double sum = 0;
    for (double t : tangents(H)) sum += rodLength / std::sqrt(1 + t * t);
    return sum;
  };
  // The reach grows with H from 0 to (N + 1) L > S: bisect on log H.
  double lo = 1e-12 * weight, hi = 1e12 * weight;
  for (int i = 0; i < 400; ++i) {
    const double mid = std::sqrt(lo * hi);
    (horizontalReach(mid) < span ? lo : hi) = mid;
  }
  Catenary c{std::sqrt(lo * hi), {Eigen::Vector2d::Zero()}};
  for (double t : tangents(c.horizontalTension)) {
    const double cosine = 1 / std::sqrt(1 + t * t);
    c.nodes.push_back(c.nodes.back() + rodLength * Eigen::Vector2d(cosine, t * cosine));
  }
  return c;
}

TEST(Catenary, ExactSolutionIsConsistent) {
  // The reference itself: it ends at the far fixed point and its rods have length L.
  const Catenary c = exactDiscreteCatenary(10, 0.2 * 9.8, 30.0, 240.0);
  ASSERT_EQ(c.nodes.size(), 12u);
  EXPECT_NEAR(c.nodes.back().x(), 240.0, 1e-9);
  EXPECT_NEAR(c.nodes.back().y(), 0.0, 1e-9);
  for (size_t i = 1; i < c.nodes.size(); ++i) {
    EXPECT_NEAR((c.nodes[i] - c.nodes[i - 1]).norm(), 30.0, 1e-9);
  }
}

TEST(Catenary, SeedRopeBridgeSettlesIntoExactCatenary) {
  Scene scene = testing::loadBuiltinScene("seed_rope_bridge");
  World<3>& world = std::get<World<3>>(scene.world);
  const auto bodies = world.bodies();
  const int start = world.findBody("start"), end = world.findBody("end");
  ASSERT_GE(start, 0);
  ASSERT_GE(end, 0);
  const Eigen::Vector3d origin = bodies[start].position;
  const double span = (bodies[end].position - origin).norm();
  const double linkMass = 1.0 / bodies[world.findBody("link1")].inverseMass;
  const double g = world.settings().gravity.norm();
  EXPECT_DOUBLE_EQ(linkMass, 0.2);  // the tutorial's inverse mass 5
  EXPECT_DOUBLE_EQ(span, 240.0);

  for (int i = 0; i < 120 * 120; ++i) world.step();  // 120 s at the scene's 120 Hz

  const Catenary exact = exactDiscreteCatenary(10, linkMass * g, 30.0, span);
  double worst = 0;
  for (int i = 1; i <= 10; ++i) {
    const Eigen::Vector3d p = bodies[world.findBody("link" + std::to_string(i))].position - origin;
    EXPECT_NEAR(p.z(), 0.0, 1e-9);
    worst = std::max(worst, (Eigen::Vector2d(p.x(), p.y()) - exact.nodes[size_t(i)]).norm());
  }
  // Within a ten-millionth of the rod length of the exact rest shape.
  EXPECT_LT(worst, 1e-7 * 30.0);
  EXPECT_LT(constraintErrors(world).max, 1e-6 * 30.0);
  // At rest each rod's impulse per step is its tension times dt; the horizontal part of
  // the first rod's tension is H.
  const auto& rod1 = *world.constraints()[0];
  const Eigen::Vector3d direction = (bodies[world.findBody("link1")].position - origin).normalized();
  const double tension = -rod1.lastStepImpulse()[0] / world.settings().dt;
  EXPECT_NEAR(std::abs(tension * direction.x()), exact.horizontalTension,
              1e-6 * exact.horizontalTension);
}

}  // namespace
}  // namespace tether
