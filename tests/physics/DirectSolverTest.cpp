// The direct solver's two factorisations against each other, the tree order against its
// promise (no fill), and the Newton position projection against C(x) = 0 on the fast
// whip (HARD_CASES P2), where an exact velocity solve alone tears the chain.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "physics/constraints/BallSocketConstraint.h"
#include "physics/constraints/WeldConstraint.h"
#include "physics/scene/SceneLoader.h"
#include "physics/solvers/ConstraintMatrix.h"
#include "physics/solvers/ExactRowSolve.h"
#include "physics/solvers/TreeElimination.h"
#include "physics/world/Measures.h"
#include "tests/support/SceneFiles.h"
#include "tests/support/TestWorlds.h"

namespace tether {
namespace {

using testing::addBody;
using testing::advanceTo;
using testing::settingsWith;

// A world stopped just before its first solver iteration after a few steps, so the rows
// have J, bias and warm-start lambda, and the velocities have work left for the solve.
template <int D>
void runToSolve(World<D>& world, int steps) {
  for (int i = 0; i < steps; ++i) world.step();
  advanceTo(world, StepPhase::SolveIteration);
}

// Both factorisations of the same rows: the same lambda to 1e-12 relative, and the tree
// used only where there is one.
template <int D>
void expectTreeEqualsSparse(const World<D>& world, bool isTree, const std::string& what) {
  ExactRowSolve<D> tree, sparse;
  sparse.setTreeEliminationAllowed(false);
  std::vector<double> byTree, bySparse;
  ASSERT_TRUE(tree.solve(world.rows(), world.bodies(), byTree)) << what;
  ASSERT_TRUE(sparse.solve(world.rows(), world.bodies(), bySparse)) << what;
  EXPECT_EQ(tree.usedTreeElimination(), isTree) << what;
  EXPECT_FALSE(sparse.usedTreeElimination()) << what;
  double largest = 0.0, difference = 0.0;
  for (size_t r = 0; r < byTree.size(); ++r) {
    largest = std::max(largest, std::abs(bySparse[r]));
    difference = std::max(difference, std::abs(byTree[r] - bySparse[r]));
  }
  EXPECT_GT(largest, 0.0) << what;
  EXPECT_LE(difference, 1e-12 * largest) << what;
  // And the tree order eliminates without fill.
  if (isTree) {
    ConstraintMatrix<D> K;
    K.updatePattern(world.rows(), world.bodies());
    TreeElimination elimination;
    elimination.analyse(K.columnStart(), K.rowIndex(), K.treeOrder());
    EXPECT_EQ(elimination.fill(), 0) << what;
  }
}

// Box links on ball-and-socket joints from pin `from` along `direction`; returns the last.
template <int D>
int addBoxChain(World<D>& world, int from, const typename Space<D>::Vec& start, const typename Space<D>::Vec& direction,
                int links, const std::string& prefix) {
  using Vec = typename Space<D>::Vec;
  Vec half = 0.05 * Vec::Ones();
  half[0] = 0.25;
  int previous = from;
  Vec previousEnd = start;
  for (int i = 0; i < links; ++i) {
    const Vec centre = start + (0.5 + i) * 0.5 * direction;
    Body<D> body;
    body.name = prefix + std::to_string(i + 1);
    body.shape = Shape<D>::box(half);
    body.position = centre;
    body.setMass(1.0 + 0.3 * i);
    const int link = world.addBody(std::move(body));
    const Vec anchorA = previousEnd - world.bodies()[size_t(previous)].position;
    world.addConstraint(std::make_unique<BallSocketConstraint<D>>(prefix + "joint" + std::to_string(i + 1), previous, link,
                                                                  anchorA, Vec(-0.25 * direction)));
    previous = link;
    previousEnd = centre + 0.25 * direction;
  }
  return previous;
}

TEST(TreeElimination, EqualsSparseLdltOnAChain) {
  World<2> world = testing::hangingChain<2>(60, 0.5, 1.0, settingsWith<2>({4.0, -9.81}, 1.0 / 60.0, 1));
  auto settings = world.settings();
  settings.solver.type = "gauss-seidel";  // the rows as any solver leaves them
  world.setSettings(settings);
  runToSolve(world, 30);
  expectTreeEqualsSparse(world, true, "point-mass chain");
}

TEST(TreeElimination, EqualsSparseLdltOnATree) {
  // A hub body with three chains of box links hanging from it, the hub on a pin: a
  // tree whose hub has four joints (its rows share entries four ways).
  for (int dimension : {2, 3}) {
    auto build = [&](auto tag) {
      constexpr int D = decltype(tag)::value;
      using Vec = typename Space<D>::Vec;
      World<D> world(settingsWith<D>(Vec(-9.81 * Vec::Unit(1)), 1.0 / 60.0, 1, 0.1, true));
      const int pin = addBody<D>(world, "pin", Shape<D>::point(), Vec::Zero(), 0.0);
      Vec down = -Vec::Unit(1);
      const int hub = addBoxChain<D>(world, pin, Vec::Zero(), down, 1, "hub");
      const Vec hubEnd = 0.5 * down;
      for (int k = 0; k < 3; ++k) {
        Vec direction = down;
        direction[0] = 0.6 * (k - 1);
        direction.normalize();
        addBoxChain<D>(world, hub, hubEnd, direction, 5 + k, "branch" + std::to_string(k));
      }
      runToSolve(world, 20);
      expectTreeEqualsSparse(world, true, "tree in " + std::to_string(D) + "D");
    };
    if (dimension == 2) build(std::integral_constant<int, 2>{});
    else build(std::integral_constant<int, 3>{});
  }
}

TEST(TreeElimination, EqualsSparseLdltOnABridgeAndFallsBackOnALoop) {
  // The loaded bridge (pinned at both ends: a path between two static bodies, a tree).
  Scene bridge = testing::loadBuiltinScene("loaded_bridge");
  std::visit([](auto& world) { runToSolve(world, 40); expectTreeEqualsSparse(world, true, "loaded bridge"); }, bridge.world);
  // A weld closing a ring of links: a loop, so the sparse LDL^T.
  World<2> ring(settingsWith<2>({0.0, -9.81}, 1.0 / 60.0, 1));
  const int pin = addBody<2>(ring, "pin", Shape<2>::point(), Eigen::Vector2d::Zero(), 0.0);
  const int first = addBoxChain<2>(ring, pin, Eigen::Vector2d::Zero(), Eigen::Vector2d(1.0, 0.0), 1, "a");
  const int last = addBoxChain<2>(ring, first, Eigen::Vector2d(0.5, 0.0), Eigen::Vector2d(0.0, -1.0), 4, "b");
  ring.addConstraint(std::make_unique<BallSocketConstraint<2>>("close", last, first, Eigen::Vector2d(0.25, 0.0),
                                                              Eigen::Vector2d(-0.25, 0.0)));
  runToSolve(ring, 10);
  expectTreeEqualsSparse(ring, false, "ring");
}

std::string whipScene(bool projectPositions) {
  return R"({"name": "whip", "dimension": 2, "gravity": [0, -9.81], "dt": 0.016666666666666666,
    "solver": {"type": "direct", "project_positions": )" +
         std::string(projectPositions ? "true" : "false") + R"(},
    "bodies": [{"name": "pin", "shape": {"type": "point"}, "position": [0, 0], "static": true}],
    "generators": [{"type": "chain", "count": 100, "prefix": "link", "from": "pin",
      "first_position": [0.25, 0], "spacing": [0.5, 0],
      "body": {"shape": {"type": "box", "half_extents": [0.25, 0.05]}, "mass": 1},
      "joint": {"type": "ball_socket", "anchor_a": [0.25, 0], "anchor_b": [-0.25, 0], "prefix": "pin"},
      "from_anchor": [0, 0]}]})";
}

// HARD_CASES P2: 100 box links released from horizontal at dt = 1/60. The exact
// velocity solve alone lets the whip's tip leave the rows' tangent plane (metres of
// error when it cracks); the Newton projection keeps every joint on C(x) = 0.
TEST(DirectSolver, NewtonProjectionHoldsTheWhipOnItsConstraints) {
  double withProjection = 0.0, without = 0.0;
  for (bool project : {true, false}) {
    Scene scene = loadScene(whipScene(project), "whip.json");
    World<2>& world = std::get<World<2>>(scene.world);
    double largest = 0.0;
    for (int i = 0; i < 300; ++i) {  // 5 s: the tip cracks at about 3 s
      world.step();
      largest = std::max(largest, constraintErrors(world).max);
    }
    ASSERT_TRUE(world.isFinite());
    (project ? withProjection : without) = largest;
  }
  EXPECT_LT(withProjection, 1e-9);
  EXPECT_GT(without, 1e-2);  // the projection is what holds it
}

// Newton steps from poses off the constraints (every rod of a chain off its length):
// max |C| falls quadratically, to round-off in a few steps.
TEST(DirectSolver, NewtonStepsConvergeQuadratically) {
  World<2> world = testing::hangingChain<2>(20, 0.5, 1.0, settingsWith<2>({0.0, -9.81}, 1.0 / 60.0, 1));
  // Shift every link sideways by a different amount: every rod is off its length.
  for (size_t i = 1; i < world.bodies().size(); ++i) world.bodies()[i].position.x() += 0.1 * std::sin(double(i));
  std::vector<Row<2>> rows(world.constraints().size());
  std::vector<double> delta;
  ExactRowSolve<2> exact;
  std::vector<double> errors;
  for (int step = 0; step < 6; ++step) {
    for (size_t c = 0; c < world.constraints().size(); ++c) world.constraints()[c]->buildRows(world.bodies(), &rows[c]);
    double largest = 0.0;
    for (const Row<2>& row : rows) largest = std::max(largest, std::abs(row.C));
    errors.push_back(largest);
    ASSERT_TRUE(exact.solvePositions(rows, world.bodies(), delta));
    for (size_t r = 0; r < rows.size(); ++r) {
      world.bodies()[size_t(rows[r].bodyA)].position += rows[r].velocityPerImpulseA * delta[r];
      world.bodies()[size_t(rows[r].bodyB)].position += rows[r].velocityPerImpulseB * delta[r];
    }
  }
  // e_{k+1} = c e_k^2 with the same c from step to step (c of the first step, within 3x)
  // until round-off.
  EXPECT_GT(errors[0], 1e-3);
  const double c = errors[1] / (errors[0] * errors[0]);
  for (size_t k = 1; k + 1 < errors.size() && errors[k] > 1e-10; ++k) {
    EXPECT_LT(errors[k + 1], 3.0 * c * errors[k] * errors[k] + 1e-14) << "step " << k;
    EXPECT_LT(errors[k + 1], 0.1 * errors[k]) << "step " << k;
  }
  EXPECT_LT(errors.back(), 1e-12);
}

}  // namespace
}  // namespace tether
