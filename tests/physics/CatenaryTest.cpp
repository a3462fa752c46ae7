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
#include <optional>
#include <vector>

#include "physics/constraints/DistanceConstraint.h"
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

// Runs a built-in bridge scene (bodies start, link1..linkN, end; rods of one length)
// for the given time and compares its rest shape with the exact discrete catenary.
// solver: the scene's own when empty; tolerance: of the rest shape, in rod lengths.
// startAtRest: place the links on the exact catenary at rest first (then the run checks
// that the solver keeps the exact equilibrium rather than finds it). sceneId: a built-in
// scene, or a scene file's path (ending .json); stabilisation: the scene's when unset.
template <int D>
void checkBridgeSettlesIntoCatenary(const std::string& sceneId, double seconds, const std::string& solver = "",
                                    double tolerance = 1e-7, int substeps = 0, bool startAtRest = false,
                                    std::optional<Stabilisation> stabilisation = {}) {
  Scene scene = sceneId.ends_with(".json") ? testing::loadSceneFile(sceneId) : testing::loadBuiltinScene(sceneId);
  World<D>& world = std::get<World<D>>(scene.world);
  using Vec = typename Space<D>::Vec;
  if (!solver.empty()) {
    auto settings = world.settings();
    settings.solver.type = solver;
    if (stabilisation) settings.solver.stabilisation = *stabilisation;
    if (substeps > 0) {
      settings.solver.substeps = substeps;
      settings.solver.iterations = 1;
    }
    world.setSettings(settings);
  }
  const auto bodies = world.bodies();
  const int start = world.findBody("start"), end = world.findBody("end");
  ASSERT_GE(start, 0);
  ASSERT_GE(end, 0);
  const int links = int(world.constraints().size()) - 1;
  const double rodLength = dynamic_cast<const DistanceConstraint<D>&>(*world.constraints()[0]).length();
  const Vec origin = bodies[start].position;
  const Vec spanDirection = (bodies[end].position - origin).normalized();
  const double span = (bodies[end].position - origin).norm();
  const double linkMass = 1.0 / bodies[world.findBody("link1")].inverseMass;
  const double g = world.settings().gravity.norm();
  ASSERT_NEAR(spanDirection.dot(world.settings().gravity), 0.0, 1e-12) << "a level bridge";

  const Catenary exact = exactDiscreteCatenary(links, linkMass * g, rodLength, span);
  const Vec down = world.settings().gravity.normalized();
  if (startAtRest) {
    for (int i = 1; i <= links; ++i) {
      Body<D>& link = world.bodies()[size_t(world.findBody("link" + std::to_string(i)))];
      link.position = origin + exact.nodes[size_t(i)].x() * spanDirection - exact.nodes[size_t(i)].y() * down;
      link.linearVelocity.setZero();
    }
  }
  const long steps = std::lround(seconds / world.settings().dt);
  for (long i = 0; i < steps; ++i) world.step();

  double worst = 0;
  for (int i = 1; i <= links; ++i) {
    const Vec p = bodies[world.findBody("link" + std::to_string(i))].position - origin;
    const Eigen::Vector2d inPlane(p.dot(spanDirection), -p.dot(down));
    EXPECT_NEAR((p - inPlane.x() * spanDirection + inPlane.y() * down).norm(), 0.0, 1e-9) << "stays in its plane";
    worst = std::max(worst, (inPlane - exact.nodes[size_t(i)]).norm());
  }
  // Within a small fraction of the rod length of the exact rest shape.
  EXPECT_LT(worst, tolerance * rodLength) << sceneId << " " << solver;
  EXPECT_LT(constraintErrors(world).max, tolerance * rodLength) << sceneId << " " << solver;
  // At rest each rod's impulse per step is its tension times dt; the horizontal part of
  // the first rod's tension is H.
  const auto& rod1 = *world.constraints()[0];
  const Vec direction = (bodies[world.findBody("link1")].position - origin).normalized();
  const double tension = -rod1.lastStepImpulse()[0] / world.settings().dt;
  EXPECT_NEAR(tension * direction.dot(spanDirection), exact.horizontalTension,
              std::max(1e-6, tolerance) * exact.horizontalTension) << sceneId << " " << solver;
}

TEST(Catenary, SeedRopeBridgeSettlesIntoExactCatenary) {
  // The tutorial's own numbers: inverse mass 5, rods of 30, ends 240 apart, 120 Hz.
  checkBridgeSettlesIntoCatenary<3>("seed_rope_bridge", 120.0);
}

// The direct solver: its rest shape is the exact catenary to 1e-6 of the rod length.
TEST(Catenary, DirectSolverSettlesIntoExactCatenary) {
  checkBridgeSettlesIntoCatenary<3>("rope_bridge_si", 120.0, "direct", 1e-6);
  checkBridgeSettlesIntoCatenary<3>("seed_rope_bridge", 120.0, "direct", 1e-6);
}

// XPBD with zero compliance and small steps (100 substeps, one iteration each) holds the
// static chain where the direct solver holds it, the exact catenary, to a few millionths
// of a rod: what is left falls as h^2 (one unconverged iteration per substep, against
// gravity's h^2 g). Settling from the straight start takes the same answer (2.4e-6 of a
// rod after 120 s; 6e-5 at 20 substeps), in 40 times the time.
TEST(Catenary, XpbdWithSmallStepsHoldsTheExactCatenary) {
  checkBridgeSettlesIntoCatenary<3>("rope_bridge_si", 3.0, "xpbd", 5e-6, 100, true);
  checkBridgeSettlesIntoCatenary<3>("rope_bridge_si", 3.0, "direct", 1e-9, 0, true);
}

// A damped hanging chain (tests/data/damped_chain.json: 15 beads of 1 kg on 16 rods of
// 2.5 m over 30 m, linear damping 0.5/s, 20 iterations, beta 0.2). With Baumgarte,
// Jacobi (relaxation 0.5) never comes to rest: the bias impulse stored in lambda comes
// back at every warm start, and twenty under-relaxed iterations take out less of it
// than returns (Gauss-Seidel at 5 iterations swings the same way; the README's solver
// table). With split impulse the position correction is never warm started, and Jacobi,
// Gauss-Seidel and the direct solver all rest on the exact catenary. Jacobi's automatic
// stabilisation (the scene's, unset) is split impulse: by default it rests.
TEST(Catenary, DampedChainRestsOnTheExactCatenaryWithSplitImpulse) {
  const std::string chain = std::string(TETHER_TEST_DATA_DIR) + "/damped_chain.json";
  for (const char* solver : {"jacobi", "gauss-seidel", "direct"}) {
    checkBridgeSettlesIntoCatenary<2>(chain, 200.0, solver, 1e-9, 0, false, Stabilisation::Split);
  }
  checkBridgeSettlesIntoCatenary<2>(chain, 200.0, "jacobi", 1e-9);        // auto: split impulse
  checkBridgeSettlesIntoCatenary<2>(chain, 200.0, "gauss-seidel", 1e-9);  // auto: Baumgarte, converged: rests too
}

TEST(Catenary, SiRopeBridgeSettlesIntoExactCatenary) {
  // Other numbers: 0.2 kg, rods of 3 m, ends 24 m apart, 60 Hz.
  checkBridgeSettlesIntoCatenary<3>("rope_bridge_si", 120.0);
}

TEST(Catenary, TwoDimensionalSiRopeBridgeSettlesIntoExactCatenary) {
  // The same bridge in 2D: the same catenary.
  checkBridgeSettlesIntoCatenary<2>("rope_bridge_2d", 120.0);
}

}  // namespace
}  // namespace tether
