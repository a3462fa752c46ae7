// The world's step against a second, independent implementation of the same textbook
// algorithm: sequential impulses (projected Gauss-Seidel) with Baumgarte bias and warm
// starting, written out here in scalars for a vertical chain, where every row is 1D:
//
//   row j joins body j (above) and j + 1:  C_j = (y_j - y_j+1) - L,  J v = v_j - v_j+1,
//   K_j = 1/m_j + 1/m_j+1,  d lambda = -(J v + beta C_j / h) / K_j
//
// Nothing is shared with physics/ but the scene: no Row, no Body, no Space. Agreement to
// round-off over hundreds of steps says the world runs exactly this loop (phases, warm
// start, bias, accumulation, semi-implicit Euler), including where the loop itself goes
// wrong (warm starting re-applies Baumgarte impulses; see the README).

#include <gtest/gtest.h>

#include <vector>

#include "tests/support/TestWorlds.h"

namespace tether {
namespace {

struct ChainCase {
  int iterations;
  double beta;
  bool warmStart;
};

constexpr int links = 10;
constexpr double linkMass = 1.0, loadMass = 20.0, rodLength = 0.5, g = 9.81, h = 1.0 / 60.0;

// Heights of bodies 1..links+1 (body 0 is the static pin at 0) after the given steps.
std::vector<double> referenceChain(const ChainCase& c, int steps) {
  const int bodies = links + 2;
  std::vector<double> inverseMass(bodies, 1.0 / linkMass), y(bodies), v(bodies, 0.0);
  inverseMass[0] = 0.0;
  inverseMass[bodies - 1] = 1.0 / loadMass;
  for (int i = 0; i < bodies; ++i) y[i] = -rodLength * i;
  std::vector<double> lambda(bodies - 1, 0.0), C(bodies - 1), K(bodies - 1);
  for (int s = 0; s < steps; ++s) {
    for (int i = 1; i < bodies; ++i) v[i] -= g * h;
    for (int j = 0; j + 1 < bodies; ++j) {
      C[j] = (y[j] - y[j + 1]) - rodLength;
      K[j] = inverseMass[j] + inverseMass[j + 1];
      if (!c.warmStart) lambda[j] = 0.0;
      v[j] += inverseMass[j] * lambda[j];
      v[j + 1] -= inverseMass[j + 1] * lambda[j];
    }
    for (int k = 0; k < c.iterations; ++k) {
      for (int j = 0; j + 1 < bodies; ++j) {
        const double jv = v[j] - v[j + 1];
        const double delta = -(jv + c.beta / h * C[j]) / K[j];
        lambda[j] += delta;
        v[j] += inverseMass[j] * delta;
        v[j + 1] -= inverseMass[j + 1] * delta;
      }
    }
    for (int i = 1; i < bodies; ++i) y[i] += h * v[i];
  }
  return std::vector<double>(y.begin() + 1, y.end());
}

std::vector<double> worldChain(const ChainCase& c, int steps) {
  using Vec = Eigen::Vector2d;
  World<2> world(testing::settingsWith<2>(Vec(0.0, -g), h, c.iterations, c.beta, c.warmStart));
  int previous = testing::addBody<2>(world, "pin", Shape<2>::point(), Vec::Zero(), 0.0);
  for (int i = 1; i <= links + 1; ++i) {
    const int body = testing::addBody<2>(world, "b" + std::to_string(i), Shape<2>::point(),
                                         Vec(0.0, -rodLength * i), i <= links ? linkMass : loadMass);
    testing::addRod(world, previous, body, rodLength);
    previous = body;
  }
  for (int s = 0; s < steps; ++s) world.step();
  std::vector<double> y;
  for (int i = 1; i <= links + 1; ++i) y.push_back(world.bodies()[i].position.y());
  return y;
}

TEST(ReferenceLoop, WorldRunsTheTextbookSequentialImpulseLoop) {
  for (const ChainCase& c : {ChainCase{8, 0.1, false}, ChainCase{8, 0.0, true}, ChainCase{30, 0.02, true},
                             ChainCase{3, 0.3, false}}) {
    const auto expected = referenceChain(c, 300);
    const auto actual = worldChain(c, 300);
    for (size_t i = 0; i < expected.size(); ++i) {
      EXPECT_NEAR(actual[i], expected[i], 1e-9) << "body " << i + 1 << ", " << c.iterations << " iterations, beta "
                                                << c.beta << ", warm start " << c.warmStart;
    }
  }
}

}  // namespace
}  // namespace tether
